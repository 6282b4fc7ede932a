// GhostedField::updateGhosts: every ghost cell of the rank's box holds the value of the
// cell it stands for - inside the grid the owning rank's (edges and corners of the box
// stencil included), beyond the grid the nearest grid cell's (OuterFill::Nearest) - on
// any rank count, and with the cut across each axis in turn; and so for several fields
// exchanged in one call (GhostedField::updateGhosts of a span), each by its own outer rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <stdexcept>

#include "FlowFields.hpp"

namespace slosh6 {
namespace {

/// A value that names its cell exactly (integers below 2^53).
double label(int i, int j, int k) {
  return i + 100.0 * j + 10000.0 * k;
}

/// A grid of n cells (the cell size does not matter to the exchange).
UniformGrid gridOf(const std::array<int, 3>& n) {
  UniformGrid grid;
  grid.n = n;
  grid.h = 0.1;
  return grid;
}

constexpr int ghostWidth = 3;  // any width the shares hold

void expectEveryGhostFromItsCell(const std::array<int, 3>& n, int unsplitAxis, int cutAxis) {
  const TankDomain domain(MPI_COMM_WORLD, gridOf(n), ghostWidth, unsplitAxis);
  if (domain.size() == 2) {
    EXPECT_EQ(domain.ranksPerAxis()[static_cast<std::size_t>(cutAxis)], 2);
  }
  GhostedField field(domain, -1.0, OuterFill::Nearest);
  forEachCell(domain.owned(), [&](int i, int j, int k) { field(i, j, k) = label(i, j, k); });
  field.updateGhosts();
  int wrong = 0;
  forEachCell(domain.ghosted(), [&](int i, int j, int k) {
    const double expected =
        label(std::clamp(i, 0, n[0] - 1), std::clamp(j, 0, n[1] - 1), std::clamp(k, 0, n[2] - 1));
    if (field(i, j, k) != expected) ++wrong;
  });
  EXPECT_EQ(wrong, 0);
}

/// The grid cell whose value ghost index i takes along an axis of `cells` cells.
int sourceCell(int i, int cells, OuterFill rule) {
  if (rule == OuterFill::Mirror) return i < 0 ? -1 - i : (i >= cells ? 2 * cells - 1 - i : i);
  return std::clamp(i, 0, cells - 1);
}

TEST(GhostExchange, FieldsTogetherHoldTheirCellsByTheirRules) {
  // Three fields in one call, each labelled apart and with another outer rule: the
  // exchanges in flight together must not mix their arrays.
  const UniformGrid grid = gridOf({16, 8, 8});
  const TankDomain domain(MPI_COMM_WORLD, grid, ghostWidth, 1);
  constexpr std::array<OuterFill, 3> rules{OuterFill::Nearest, OuterFill::Mirror, OuterFill::Zero};
  constexpr double apart = 1e6;  // labels of field f: label + f * apart, all distinct
  std::array<GhostedField, 3> fields{GhostedField(domain, -1.0, rules[0]),
                                     GhostedField(domain, -1.0, rules[1]),
                                     GhostedField(domain, -1.0, rules[2])};
  for (std::size_t f = 0; f < fields.size(); ++f) {
    forEachCell(domain.owned(), [&](int i, int j, int k) {
      fields[f](i, j, k) = label(i, j, k) + static_cast<double>(f) * apart;
    });
  }
  GhostedField::updateGhosts(fields);
  const std::array<int, 3>& n = grid.n;
  for (std::size_t f = 0; f < fields.size(); ++f) {
    int wrong = 0;
    forEachCell(domain.ghosted(), [&](int i, int j, int k) {
      double expected = 0.0;
      if (rules[f] != OuterFill::Zero || domain.inGrid(i, j, k)) {
        expected = label(sourceCell(i, n[0], rules[f]), sourceCell(j, n[1], rules[f]),
                         sourceCell(k, n[2], rules[f])) +
                   static_cast<double>(f) * apart;
      }
      if (fields[f](i, j, k) != expected) ++wrong;
    });
    EXPECT_EQ(wrong, 0) << "field " << f;
  }
}

TEST(GhostExchange, FieldsOfDifferentDomainsAreRefused) {
  const UniformGrid grid = gridOf({16, 8, 8});
  const TankDomain first(MPI_COMM_WORLD, grid, ghostWidth),
      second(MPI_COMM_WORLD, grid, ghostWidth);
  std::array<GhostedField, 2> fields{GhostedField(first), GhostedField(second)};
  EXPECT_THROW(GhostedField::updateGhosts(fields), std::invalid_argument);
}

TEST(GhostExchange, EveryGhostHoldsItsCell) {
  // Two ranks cut the long axis: x, y, z in turn.
  for (int axis = 0; axis < 3; ++axis) {
    std::array<int, 3> n{8, 8, 8};
    n[static_cast<std::size_t>(axis)] = 16;
    SCOPED_TRACE(::testing::Message() << n[0] << " x " << n[1] << " x " << n[2] << " cells");
    expectEveryGhostFromItsCell(n, (axis + 1) % 3, axis);
  }
}

}  // namespace
}  // namespace slosh6
