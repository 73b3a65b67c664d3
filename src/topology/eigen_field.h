// eigen_field.h — which of the two eigenvector fields a line or direction belongs to, and the
// tensor sources that topology code samples.
#pragma once

#include <optional>

#include "field/point_locator.h"
#include "field/tensor_field.h"

namespace tl {

enum class EigenField { kMajor, kMinor };

inline const char* to_string(EigenField f) {
  return f == EigenField::kMajor ? "major" : "minor";
}
inline EigenField other(EigenField f) {
  return f == EigenField::kMajor ? EigenField::kMinor : EigenField::kMajor;
}

// Anything that can give a tensor at a point, or say the point is outside the domain.
// The mesh field is the production source; tests plug in closed-form fields.
class TensorSource {
 public:
  virtual ~TensorSource() = default;
  virtual std::optional<SymTensor2> sample(Vec2 p) const = 0;
};

// The piecewise-linear field of a TensorField2: with a point locator of its own, or with one
// already built for a mesh of the same points and triangles (a field and its scaled copy share
// one), which must outlive the source.
class MeshTensorSource final : public TensorSource {
 public:
  explicit MeshTensorSource(const TensorField2& field)
      : field_(field), own_(std::in_place, field.mesh), locator_(*own_) {}
  MeshTensorSource(const TensorField2& field, const PointLocator& locator)
      : field_(field), locator_(locator) {}
  MeshTensorSource(const MeshTensorSource&) = delete;  // locator_ may point into own_
  MeshTensorSource& operator=(const MeshTensorSource&) = delete;
  std::optional<SymTensor2> sample(Vec2 p) const override {
    return interpolate(field_, locator_, p);
  }
  const PointLocator& locator() const { return locator_; }
  const TensorField2& field() const { return field_; }

 private:
  const TensorField2& field_;
  std::optional<PointLocator> own_;
  const PointLocator& locator_;
};

}  // namespace tl
