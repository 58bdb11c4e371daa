#include "symhex/meridian/make_meridian_inputs.h"

namespace symhex {

std::vector<MeridianComponentInput> make_meridian_inputs(const ClassifyResult& classification) {
  std::vector<MeridianComponentInput> inputs;
  for (const ComponentSymmetry& cs : classification.components) {
    MeridianComponentInput in;
    in.triangle_face.assign(cs.triangle_face.begin(), cs.triangle_face.end());
    for (const ClassifiedFace& f : cs.faces) {
      const bool revolution = f.cls == SymmetryClass::kAxisymmetric || f.cls == SymmetryClass::kPseudoAxisymmetric;
      in.face_role.push_back(revolution ? MeridianFaceRole::kRevolution : MeridianFaceRole::kFootprint);
      int order = revolution ? 0 : 1;
      if (f.group >= 0 && f.group < static_cast<int>(cs.groups.size())) order = cs.groups[f.group].order;
      in.face_order.push_back(order);
      // Partial: a face of revolution that does not cover every angle θ (a pseudo-axisymmetric
      // face with holes still covers every angle and can touch another face all round).
      in.face_partial.push_back(revolution && !f.full_extent ? 1 : 0);
    }
    inputs.push_back(std::move(in));
  }
  return inputs;
}

}  // namespace symhex
