// The interface benchmark's lug contact (bench_interfaces and the interface tests).
#include "models/models.h"

namespace symhex::models {

Assembly make_lug_contact(int divisions, int layers_over_lugs, bool shift_one_lug) {
  std::vector<double> zs{0};
  for (int k = 0; k <= layers_over_lugs; ++k) zs.push_back(6 + 18.0 * k / layers_over_lugs);
  zs.push_back(30);
  const int layers = static_cast<int>(zs.size()) - 1;
  CylindricalGrid hub(divisions, {20, 40, 50}, zs), casing(divisions, {50, 60}, zs);
  hub.set(0, divisions, 0, 1, 0, layers, true);
  casing.set(0, divisions, 0, 1, 0, layers, true);
  for (int j = 0; j < 10; ++j) {
    const int shift = shift_one_lug && j == 3 ? divisions / 120 : 0;
    hub.set(j * divisions / 10 - divisions / 40 + shift, divisions / 20, 1, 2, 1, layers - 1, true);
  }
  Assembly a;
  a.components = {{"hub", "", 0, mesh_cylindrical_grid(hub)}, {"casing", "", 0, mesh_cylindrical_grid(casing)}};
  return a;
}

}  // namespace symhex::models
