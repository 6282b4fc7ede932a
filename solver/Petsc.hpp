#pragma once
/*
 * Ownership and error checking for PETSc objects, in the manner of PETSc's own examples
 * but for C++: every call goes through SLOSH6_PETSC(...), which throws PetscFailure with
 * the call and the PETSc error text when it fails; every object lives in a handle that
 * destroys it (DMDestroy, VecDestroy, MatDestroy, KSPDestroy, ...). PetscSession brackets
 * PetscInitialize / PetscFinalize; nothing is global beyond what PETSc itself keeps.
 */
#include <petscdmda.h>
#include <petscksp.h>
#include <petscsf.h>

#include <stdexcept>
#include <string>
#include <utility>

namespace slosh6 {

class PetscFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throw PetscFailure if a PETSc call failed.
inline void petscCheck(PetscErrorCode code, const char* call) {
  if (code == 0) return;
  const char* text = nullptr;
  PetscErrorMessage(code, &text, nullptr);
  throw PetscFailure(std::string("PETSc: ") + call + " failed: " + (text ? text : "?"));
}

#define SLOSH6_PETSC(call) ::slosh6::petscCheck((call), #call)

/// A PETSc object handle destroyed with its XDestroy(&obj).
template <class T, PetscErrorCode (*Destroy)(T*)>
class PetscHandle {
 public:
  PetscHandle() = default;
  explicit PetscHandle(T obj) : obj_(obj) {}
  ~PetscHandle() { reset(); }
  PetscHandle(const PetscHandle&) = delete;
  PetscHandle& operator=(const PetscHandle&) = delete;
  PetscHandle(PetscHandle&& o) noexcept : obj_(std::exchange(o.obj_, nullptr)) {}
  PetscHandle& operator=(PetscHandle&& o) noexcept {
    if (this != &o) {
      reset();
      obj_ = std::exchange(o.obj_, nullptr);
    }
    return *this;
  }
  [[nodiscard]] T get() const { return obj_; }
  /// For PETSc calls that create the object: XCreate(..., handle.out()).
  T* out() {
    reset();
    return &obj_;
  }
  void reset() {
    if (obj_ != nullptr) (void)Destroy(&obj_);
    obj_ = nullptr;
  }
  explicit operator bool() const { return obj_ != nullptr; }

 private:
  T obj_ = nullptr;
};

using DmHandle = PetscHandle<DM, DMDestroy>;
using VecHandle = PetscHandle<Vec, VecDestroy>;
using MatHandle = PetscHandle<Mat, MatDestroy>;
using KspHandle = PetscHandle<KSP, KSPDestroy>;
using VecScatterHandle = PetscHandle<VecScatter, VecScatterDestroy>;
using IsHandle = PetscHandle<IS, ISDestroy>;
using SfHandle = PetscHandle<PetscSF, PetscSFDestroy>;
using NullSpaceHandle = PetscHandle<MatNullSpace, MatNullSpaceDestroy>;

/// PetscInitialize / PetscFinalize around a scope (after MPI_Init, before MPI_Finalize).
class PetscSession {
 public:
  PetscSession(int* argc, char*** argv) {
    SLOSH6_PETSC(PetscInitialize(argc, argv, nullptr, nullptr));
  }
  ~PetscSession() { (void)PetscFinalize(); }
  PetscSession(const PetscSession&) = delete;
  PetscSession& operator=(const PetscSession&) = delete;
};

/// Read access to a Vec's local array for the lifetime of the object.
class VecReadArray {
 public:
  explicit VecReadArray(Vec v) : v_(v) { SLOSH6_PETSC(VecGetArrayRead(v_, &data_)); }
  ~VecReadArray() { (void)VecRestoreArrayRead(v_, &data_); }
  VecReadArray(const VecReadArray&) = delete;
  VecReadArray& operator=(const VecReadArray&) = delete;
  [[nodiscard]] const PetscScalar* data() const { return data_; }

 private:
  Vec v_;
  const PetscScalar* data_ = nullptr;
};

/// Write access to a Vec's local array for the lifetime of the object.
class VecWriteArray {
 public:
  explicit VecWriteArray(Vec v) : v_(v) { SLOSH6_PETSC(VecGetArray(v_, &data_)); }
  ~VecWriteArray() { (void)VecRestoreArray(v_, &data_); }
  VecWriteArray(const VecWriteArray&) = delete;
  VecWriteArray& operator=(const VecWriteArray&) = delete;
  [[nodiscard]] PetscScalar* data() const { return data_; }

 private:
  Vec v_;
  PetscScalar* data_ = nullptr;
};

}  // namespace slosh6
