#include "output/Hdf5.hpp"

#include <stdexcept>

namespace slosh6::h5 {

Handle::Handle(hid_t id, Closer closer, const std::string& what) : id_(id), closer_(closer) {
  if (id < 0) throw std::runtime_error("HDF5: " + what + " failed");
}

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = std::exchange(o.id_, H5I_INVALID_HID);
    closer_ = o.closer_;
  }
  return *this;
}

void Handle::reset() {
  if (id_ >= 0 && closer_ != nullptr) closer_(id_);
  id_ = H5I_INVALID_HID;
}

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: " + what + " failed");
}

Handle createFile(const std::string& path, bool latestFormat) {
  const Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "file access list for " + path);
  if (latestFormat) {
    check(H5Pset_libver_bounds(access.id(), H5F_LIBVER_LATEST, H5F_LIBVER_LATEST),
          "file format of " + path);
  }
  return {H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.id()), H5Fclose,
          "creating " + path};
}

Handle openFileReadOnly(const std::string& path) {
  return {H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "opening " + path};
}

Handle openFileReadOnlySwmr(const std::string& path) {
  return {H5Fopen(path.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, H5P_DEFAULT), H5Fclose,
          "opening " + path + " (single-writer/multiple-reader)"};
}

std::vector<double> readRows(hid_t file, const std::string& path, std::size_t& columns) {
  const Handle set(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose, "opening " + path);
  const Handle space(H5Dget_space(set.id()), H5Sclose, "dataspace of " + path);
  const int rank = H5Sget_simple_extent_ndims(space.id());
  if (rank < 1 || rank > 2) throw std::runtime_error("HDF5: " + path + " is not a table");
  hsize_t dims[2] = {0, 1};
  check(H5Sget_simple_extent_dims(space.id(), dims, nullptr), "extent of " + path);
  columns = rank == 2 ? static_cast<std::size_t>(dims[1]) : 1;
  std::vector<double> values(static_cast<std::size_t>(dims[0]) * columns);
  if (!values.empty()) {
    check(H5Dread(set.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
          "reading " + path);
  }
  return values;
}

Handle createGroup(hid_t parent, const std::string& name) {
  return {H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
          "creating group " + name};
}

void writeAttribute(hid_t object, const std::string& name, const std::string& value) {
  const Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "string type for " + name);
  check(H5Tset_size(type.id(), value.empty() ? 1 : value.size()), "sizing attribute " + name);
  check(H5Tset_strpad(type.id(), H5T_STR_NULLPAD), "padding attribute " + name);
  const Handle space(H5Screate(H5S_SCALAR), H5Sclose, "dataspace for " + name);
  const Handle attr(
      H5Acreate2(object, name.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
      "creating attribute " + name);
  const std::string padded = value.empty() ? std::string(1, '\0') : value;
  check(H5Awrite(attr.id(), type.id(), padded.data()), "writing attribute " + name);
}

void writeAttribute(hid_t object, const std::string& name, double value) {
  const Handle space(H5Screate(H5S_SCALAR), H5Sclose, "dataspace for " + name);
  const Handle attr(
      H5Acreate2(object, name.c_str(), H5T_NATIVE_DOUBLE, space.id(), H5P_DEFAULT, H5P_DEFAULT),
      H5Aclose, "creating attribute " + name);
  check(H5Awrite(attr.id(), H5T_NATIVE_DOUBLE, &value), "writing attribute " + name);
}

ExtendibleDataset::ExtendibleDataset(hid_t parent, const std::string& name, std::size_t columns,
                                     const std::string& units, std::size_t chunkRows)
    : columns_(columns), name_(name) {
  const int rank = columns == 0 ? 1 : 2;
  const hsize_t initial[2] = {0, columns};
  const hsize_t maximum[2] = {H5S_UNLIMITED, columns};
  const hsize_t chunk[2] = {chunkRows, columns == 0 ? 1 : columns};
  const Handle space(H5Screate_simple(rank, initial, maximum), H5Sclose, "dataspace of " + name);
  const Handle plist(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "properties of " + name);
  check(H5Pset_chunk(plist.id(), rank, chunk), "chunking " + name);
  dataset_ = Handle(H5Dcreate2(parent, name.c_str(), H5T_NATIVE_DOUBLE, space.id(), H5P_DEFAULT,
                               plist.id(), H5P_DEFAULT),
                    H5Dclose, "creating dataset " + name);
  writeAttribute(dataset_.id(), "units", units);
}

void ExtendibleDataset::append(const std::vector<double>& values) {
  const std::size_t width = columns_ == 0 ? 1 : columns_;
  const std::size_t added = values.size() / width;
  if (added == 0) return;
  const int rank = columns_ == 0 ? 1 : 2;
  const hsize_t size[2] = {rows_ + added, columns_};
  check(H5Dset_extent(dataset_.id(), size), "extending " + name_);
  const Handle file(H5Dget_space(dataset_.id()), H5Sclose, "file space of " + name_);
  const hsize_t start[2] = {rows_, 0};
  const hsize_t count[2] = {added, columns_};
  check(H5Sselect_hyperslab(file.id(), H5S_SELECT_SET, start, nullptr, count, nullptr),
        "selecting rows of " + name_);
  const Handle memory(H5Screate_simple(rank, count, nullptr), H5Sclose, "memory space of " + name_);
  check(H5Dwrite(dataset_.id(), H5T_NATIVE_DOUBLE, memory.id(), file.id(), H5P_DEFAULT,
                 values.data()),
        "writing " + name_);
  rows_ += added;
}

}  // namespace slosh6::h5
