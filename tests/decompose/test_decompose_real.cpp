// Decomposition of real models from ../shared/data (see /work/shared/data/README.md).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "support/test_support.h"
#include "symhex/classify/classify_assembly.h"
#include "symhex/decompose/decompose_assembly.h"
#include "symhex/io/read_assembly.h"
#include "symhex/meridian/make_meridian_inputs.h"

using namespace symhex;

namespace {

struct Run {
  Assembly assembly;
  ClassifyResult cls;
  MeridianArrangement arr;
  Emr emr;
};

Run decompose_files(const std::vector<std::string>& files) {
  Run r;
  std::vector<std::string> paths;
  for (const auto& f : files) paths.push_back(test::shared_data(f).string());
  r.assembly = read_assembly(paths);
  r.cls = classify_assembly(r.assembly, std::nullopt, {}, {});
  r.arr = build_meridian_arrangement(r.assembly, r.cls.axis, make_meridian_inputs(r.cls));
  r.emr = decompose_assembly(r.assembly, r.cls, r.arr, {});
  return r;
}

/// Each master component's cells add up to its volume plus its congruent members' within 1e-4.
void check_volume_accounting(const Run& r) {
  const std::size_t n = r.assembly.components.size();
  std::vector<double> vol(n, 0), expected(n, 0);
  for (const auto& c : r.emr.cells) vol[c.component] += c.volume;
  for (std::size_t c = 0; c < n; ++c) {
    std::int32_t m = static_cast<std::int32_t>(c);
    for (const auto& cg : r.emr.congruent)
      for (auto mem : cg.members)
        if (mem == static_cast<std::int32_t>(c)) m = cg.master;
    expected[m] += r.assembly.components[c].mesh.volume();
  }
  // 1e-4 relative, with a margin of 1e-7 of the whole assembly's volume: turbo3d's
  // t3d_impeller_03 is a 0.13 x 0.07 x 0.12 box artefact (12 triangles, volume 1.7e-4),
  // smaller than the contact tolerance, whose footprint the cell graph drops as a sliver (with a
  // warning, checked in the test).
  double total = 0;
  for (double e : expected) total += e;
  for (std::size_t c = 0; c < n; ++c) {
    if (expected[c] == 0) continue;
    INFO("component " << r.assembly.components[c].name);
    CHECK(vol[c] == Approx(expected[c]).epsilon(1e-4).margin(1e-7 * total));
  }
  const auto& vf = r.emr.volume_fractions;
  CHECK(vf.axisymmetric + vf.cyclic + vf.transition + vf.residual == Approx(1.0).epsilon(1e-9));
}

void print_fractions(const std::string& name, const Emr& e) {
  const auto& vf = e.volume_fractions;
  std::printf("%s: %zu cells; axisymmetric %.1f%%, cyclic %.1f%%, transition %.1f%%, residual %.1f%%\n", name.c_str(),
              e.cells.size(), 100 * vf.axisymmetric, 100 * vf.cyclic, 100 * vf.transition, 100 * vf.residual);
}

}  // namespace

// The 9 blades are separate solids (t3d_impeller_01, 02, 04..10; 03 is a 0.00017 mm³ sliver
// box, 11 the hub), tessellated separately (1552..1634 triangles each).
TEST_CASE("turbo3d impeller: the blades are one master plus 8 rotations, the twisted blade is residual", "[decompose][real]") {
  const Run r = decompose_files({"turbo3d_impeller/t3d_impeller_assembly.obj"});
  print_fractions("turbo3d_impeller", r.emr);
  REQUIRE(r.assembly.components.size() == 11);
  REQUIRE(r.emr.congruent.size() == 1);
  const auto& cg = r.emr.congruent[0];
  CHECK(cg.members.size() == 9);
  // Members list the master (rotation 0) and eight others, rotated by distinct multiples of about 2π/9.
  std::vector<double> steps;
  for (double a : cg.rotations_rad) {
    const double k = a / (2 * M_PI / 9);
    CHECK(std::abs(k - std::round(k)) < 0.05);
    steps.push_back(std::round(k));
  }
  std::sort(steps.begin(), steps.end());
  CHECK(std::unique(steps.begin(), steps.end()) == steps.end());
  // Members other than the master get no cells.
  for (const auto& c : r.emr.cells) {
    bool member = false;
    for (auto m : cg.members) member = member || (m == c.component && m != cg.master);
    CHECK_FALSE(member);
  }
  // The blade twists about the axis along its sweep: residual, with a warning naming it.
  bool twisted = false;
  for (const auto& w : r.emr.warnings) twisted = twisted || (w.find("twisted") != std::string::npos && w.find("t3d_impeller") != std::string::npos);
  CHECK(twisted);
  int residual = 0;
  for (const auto& c : r.emr.cells) residual += c.kind == CellKind::kResidual;
  CHECK(residual > 0);
  // The blade column extends through the hub (interfaces do not stop it), so both are residual.
  CHECK(r.emr.volume_fractions.residual > 0.99);
  // t3d_impeller_03, the box artefact below the contact tolerance, gets no cell, and says so.
  std::size_t no_cell = 0;
  bool named = false;
  for (const auto& w : r.emr.warnings)
    if (w.find("has no cell") != std::string::npos) {
      ++no_cell;
      named = named || w.find("'t3d_impeller_03'") != std::string::npos;
    }
  CHECK(no_cell == 1);
  CHECK(named);
  check_volume_accounting(r);
}
