#include "FieldOutput.hpp"

#include <petscviewerhdf5.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace slosh6 {
namespace {

using ViewerHandle = PetscHandle<PetscViewer, PetscViewerDestroy>;

std::string snapshotName(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "fields_%05zu.h5", index);
  return name;
}

const char* fieldNames[] = {"c", "p", "u_x", "u_y", "u_z", "solid", "kappa"};

}  // namespace

FieldOutput::FieldOutput(const TankDomain& domain, std::string directory,
                         std::vector<double> earlierTimes)
    : domain_(domain), directory_(std::move(directory)), times_(std::move(earlierTimes)) {
  if (domain_.rank() == 0) std::filesystem::create_directories(directory_ + "/fields");
  MPI_Barrier(domain_.comm());
  SLOSH6_PETSC(DMCreateGlobalVector(domain_.dm(), global_.out()));
}

void FieldOutput::write(const FlowFields& f, double t) {
  const std::string path = directory_ + "/fields/" + snapshotName(times_.size());
  ViewerHandle viewer;
  SLOSH6_PETSC(PetscViewerHDF5Open(domain_.comm(), path.c_str(), FILE_MODE_WRITE, viewer.out()));
  GhostedField scratch(domain_);
  const auto writeField = [&](const char* name, const GhostedField& field) {
    field.toGlobal(global_.get());
    SLOSH6_PETSC(PetscObjectSetName(reinterpret_cast<PetscObject>(global_.get()), name));
    SLOSH6_PETSC(VecView(global_.get(), viewer.get()));
  };
  writeField("c", f.c);
  writeField("p", f.p);
  for (int d = 0; d < 3; ++d) {
    const Array3<const double> u = f.u[static_cast<std::size_t>(d)].view();
    forEachCell(domain_.owned(), [&](int i, int j, int k) {
      scratch(i, j, k) = 0.5 * (u(i, j, k) + u.shifted(i, j, k, d, 1));
    });
    writeField(fieldNames[2 + d], scratch);
  }
  forEachCell(domain_.owned(),
              [&](int i, int j, int k) { scratch(i, j, k) = 1.0 - f.volume(i, j, k); });
  writeField("solid", scratch);
  writeField("kappa", f.kappa);
  writeField("face_u_x", f.u[0]);
  writeField("face_u_y", f.u[1]);
  writeField("face_u_z", f.u[2]);
  SLOSH6_PETSC(PetscViewerHDF5WriteAttribute(viewer.get(), "/", "time", PETSC_DOUBLE, &t));
  viewer.reset();
  times_.push_back(t);
  if (domain_.rank() == 0) writeXdmf();
}

double FieldOutput::read(const TankDomain& domain, const std::string& path, FlowFields& f) {
  ViewerHandle viewer;
  SLOSH6_PETSC(PetscViewerHDF5Open(domain.comm(), path.c_str(), FILE_MODE_READ, viewer.out()));
  readFields(domain, viewer.get(), f);
  double t = 0.0;
  SLOSH6_PETSC(PetscViewerHDF5ReadAttribute(viewer.get(), "/", "time", PETSC_DOUBLE, nullptr, &t));
  return t;
}

void FieldOutput::readFields(const TankDomain& domain, PetscViewer viewer, FlowFields& f) {
  VecHandle global;
  SLOSH6_PETSC(DMCreateGlobalVector(domain.dm(), global.out()));
  const auto readField = [&](const char* name, GhostedField& field) {
    SLOSH6_PETSC(PetscObjectSetName(reinterpret_cast<PetscObject>(global.get()), name));
    SLOSH6_PETSC(VecLoad(global.get(), viewer));
    field.fromGlobal(global.get());
    field.updateGhosts();
  };
  readField("c", f.c);
  readField("p", f.p);
  readField("face_u_x", f.u[0]);
  readField("face_u_y", f.u[1]);
  readField("face_u_z", f.u[2]);
}

void FieldOutput::writeXdmf() const {
  const UniformGrid& g = domain_.grid();
  std::ostringstream dims, cells;
  dims << g.n[2] + 1 << " " << g.n[1] + 1 << " " << g.n[0] + 1;
  cells << g.n[2] << " " << g.n[1] << " " << g.n[0];
  const std::string tmp = directory_ + "/fields.xdmf.tmp";
  {
    std::ofstream x(tmp);
    x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
      << "  <Grid Name=\"tank\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t s = 0; s < times_.size(); ++s) {
      const std::string file = "fields/" + snapshotName(s);
      x << "   <Grid Name=\"t" << s << "\" GridType=\"Uniform\">\n"
        << "    <Time Value=\"" << times_[s] << "\"/>\n"
        << "    <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" << dims.str() << "\"/>\n"
        << "    <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
        << "     <DataItem Dimensions=\"3\" Format=\"XML\">" << g.origin.z() << " " << g.origin.y()
        << " " << g.origin.x() << "</DataItem>\n"
        << "     <DataItem Dimensions=\"3\" Format=\"XML\">" << g.h << " " << g.h << " " << g.h
        << "</DataItem>\n    </Geometry>\n";
      const auto item = [&](const char* name) {
        return "<DataItem Dimensions=\"" + cells.str() +
               "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" + file + ":/" + name +
               "</DataItem>";
      };
      for (const char* name : {"c", "p", "solid", "kappa"}) {
        x << "    <Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"Cell\">"
          << item(name) << "</Attribute>\n";
      }
      x << "    <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Cell\">\n"
        << "     <DataItem ItemType=\"Function\" Function=\"JOIN($0, $1, $2)\" Dimensions=\""
        << cells.str() << " 3\">\n      " << item("u_x") << "\n      " << item("u_y") << "\n      "
        << item("u_z") << "\n     </DataItem>\n    </Attribute>\n   </Grid>\n";
    }
    x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  }
  std::filesystem::rename(tmp, directory_ + "/fields.xdmf");
}

}  // namespace slosh6
