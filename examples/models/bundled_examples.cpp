// The five bundled examples (DESIGN.md; issue 2 item 10), all about the axis
// (0,0,0)+(0,0,1), curved faces at 2° per facet or finer.
#include <cmath>
#include <limits>
#include <stdexcept>

#include "models/models.h"

namespace symhex::models {

namespace {

constexpr int kSeg = 180;  // 2° per facet
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double ring_area(double r_in, double r_out, int seg) {
  return regular_polygon_area(r_out, seg) - regular_polygon_area(r_in, seg);
}
double smooth_ring_area(double r_in, double r_out) { return M_PI * (r_out * r_out - r_in * r_in); }
// Smooth volume of an annular sector of angular width `angle`.
double smooth_sector(double angle, double r_in, double r_out, double h) {
  return 0.5 * angle * (r_out * r_out - r_in * r_in) * h;
}
// Faceted (closed-form) volume of an annular sector spanning `cells` divisions of kSeg.
double faceted_sector(int cells, double r_in, double r_out, double h) {
  return cells * 0.5 * std::sin(2 * M_PI / kSeg) * (r_out * r_out - r_in * r_in) * h;
}

// ---- (a) hub + casing, paper Fig. 5 -------------------------------------------------------
// Hub: ring r ∈ [20, 40], z ∈ [0, 30]. Ten pads (8 divisions = 16° wide, centred on 36°·j)
// reach from r = 40 to the casing bore r = 50 over z ∈ [6, 24]; each pad's outer face has a
// pocket (4 divisions = 8°, z ∈ [11, 19], 3 deep), so the contact face is a rectangle with an
// inner loop. The hub is one cylindrical grid of 180 divisions, the casing a revolve of 180:
// the pad tips are ring_point(50, i, 180, z) and lie exactly on the casing's bore facets.
constexpr double kHubBore = 20, kHubOuter = 40, kPocketR = 47, kCasingIn = 50, kCasingOut = 60, kH = 30;
constexpr int kPads = 10, kPadCells = 8, kPocketCells = 4;

CylindricalGrid hub_grid() {
  CylindricalGrid g(kSeg, {kHubBore, kHubOuter, kPocketR, kCasingIn}, {0, 6, 11, 19, 24, kH});
  g.set(0, kSeg, 0, 1, 0, 5, true);
  for (int j = 0; j < kPads; ++j) {
    const int c = j * kSeg / kPads;
    g.set(c - kPadCells / 2, kPadCells, 1, 3, 1, 4, true);
    g.set(c - kPocketCells / 2, kPocketCells, 2, 3, 2, 3, false);
  }
  return g;
}

std::vector<Component> build_hub_casing() {
  return {{"hub", "", 0, mesh_cylindrical_grid(hub_grid())},
          {"casing", "", 0, make_annulus(kCasingIn, kCasingOut, 0, kH, kSeg)}};
}

ExampleInfo info_hub_casing() {
  ExampleInfo e;
  e.file = "hub_casing.obj";
  e.description = "Hub (ring r 20-40) with 10 pads reaching the bore (r 50) of an outer casing ring (r 50-60); "
                  "each pad's contact face has a pocket, i.e. an inner loop (paper Fig. 5)";
  const double pad_angle = kPadCells * 2 * M_PI / kSeg, pocket_angle = kPocketCells * 2 * M_PI / kSeg;
  const double hub_smooth = smooth_ring_area(kHubBore, kHubOuter) * kH +
                            kPads * (smooth_sector(pad_angle, kHubOuter, kCasingIn, 18) -
                                     smooth_sector(pocket_angle, kPocketR, kCasingIn, 8));
  e.components.push_back({"hub", hub_grid().volume(), hub_smooth, kPads,
                          "C10: 10 pads, each with a pocket in its outer face; the ring itself axisymmetric"});
  e.components.push_back({"casing", ring_area(kCasingIn, kCasingOut, kSeg) * kH,
                          smooth_ring_area(kCasingIn, kCasingOut) * kH, 0, "axisymmetric ring"});
  e.contacts = {"hub pad tips (r = 50, z 6-24) on the casing bore: same 180 divisions, identical facet planes"};
  return e;
}

// ---- (b) two stacked discs, C10 and C4, paper Fig. 7 ---------------------------------------
// Disc A: r ∈ [20, 80], z ∈ [0, 15], 10 through holes r = 5 on the 60 circle (at 36°·j).
// Disc B: r ∈ [20, 80], z ∈ [15, 27], 4 through holes r = 6 on the 45 circle (at 45° + 90°·j).
// Both caps at z = 15 are triangulated from the same loop set (rims, bores, all 14 holes), so
// the shared region is the same triangles on both sides.
constexpr double kDiscBore = 20, kDiscOuter = 80, kZa = 15, kZb = 27;
constexpr double kHoleA = 5, kPitchA = 60, kHoleB = 6, kPitchB = 45;

std::vector<std::vector<Vec2>> holes_a() {
  std::vector<std::vector<Vec2>> h;
  for (int j = 0; j < 10; ++j) {
    const double t = division_angle(j, 10);
    h.push_back(make_regular_polygon({kPitchA * std::cos(t), kPitchA * std::sin(t)}, kHoleA, kSeg));
  }
  return h;
}
std::vector<std::vector<Vec2>> holes_b() {
  std::vector<std::vector<Vec2>> h;
  for (int j = 0; j < 4; ++j) {
    const double t = division_angle(j, 4, M_PI / 4);
    h.push_back(make_regular_polygon({kPitchB * std::cos(t), kPitchB * std::sin(t)}, kHoleB, kSeg));
  }
  return h;
}
Polygon2 disc_region(const std::vector<std::vector<Vec2>>& holes) {
  Polygon2 r;
  r.outer = make_regular_polygon({0, 0}, kDiscOuter, kSeg);
  r.holes.push_back(make_regular_polygon({0, 0}, kDiscBore, kSeg));
  r.holes.insert(r.holes.end(), holes.begin(), holes.end());
  return r;
}

std::vector<Component> build_discs() {
  const auto ha = holes_a(), hb = holes_b();
  return {{"disc_c10", "", 0, extrude_polygon(disc_region(ha), 0, kZa, {}, hb)},
          {"disc_c4", "", 0, extrude_polygon(disc_region(hb), kZa, kZb, ha, {})}};
}

ExampleInfo info_discs() {
  ExampleInfo e;
  e.file = "discs_c10_c4.obj";
  e.description = "Two stacked discs (r 20-80): the lower (z 0-15) with 10 through holes, the upper (z 15-27) "
                  "with 4 through holes, meeting at z = 15 (paper Fig. 7)";
  const double base = ring_area(kDiscBore, kDiscOuter, kSeg), sbase = smooth_ring_area(kDiscBore, kDiscOuter);
  e.components.push_back({"disc_c10", (base - 10 * regular_polygon_area(kHoleA, kSeg)) * kZa,
                          (sbase - 10 * M_PI * kHoleA * kHoleA) * kZa, 10, "C10: 10 through holes"});
  e.components.push_back({"disc_c4", (base - 4 * regular_polygon_area(kHoleB, kSeg)) * (kZb - kZa),
                          (sbase - 4 * M_PI * kHoleB * kHoleB) * (kZb - kZa), 4, "C4: 4 through holes"});
  e.contacts = {"disc_c10 top and disc_c4 bottom at z = 15: one triangulation of the shared plane (the holes of "
                "each disc are imprinted on the other)"};
  return e;
}

// ---- (c) flange with hub, bore and bolt holes ------------------------------------------------
// Plate r 15-90, z 0-12, with 8 bolt holes r = 6 on the 65 circle, and a hub r 15-35 up to
// z 40: two stacked extrusion layers (one continuous bore wall), no boolean.
constexpr double kFlBore = 15, kFlOuter = 90, kFlT = 12, kFlHub = 35, kFlTop = 40, kBolt = 6, kBoltPitch = 65;
constexpr int kBolts = 8;

std::vector<Component> build_flange() {
  Polygon2 plate, hub;
  plate.outer = make_regular_polygon({0, 0}, kFlOuter, kSeg);
  plate.holes.push_back(make_regular_polygon({0, 0}, kFlBore, kSeg));
  for (int j = 0; j < kBolts; ++j) {
    const double t = division_angle(j, kBolts);
    plate.holes.push_back(make_regular_polygon({kBoltPitch * std::cos(t), kBoltPitch * std::sin(t)}, kBolt, kSeg));
  }
  hub.outer = make_regular_polygon({0, 0}, kFlHub, kSeg);
  hub.holes.push_back(make_regular_polygon({0, 0}, kFlBore, kSeg));
  return {{"flange", "", 0, extrude_layers({{plate, 0, kFlT}, {hub, kFlT, kFlTop}})}};
}

ExampleInfo info_flange() {
  ExampleInfo e;
  e.file = "flange.obj";
  e.description = "Flange: plate r 15-90 (z 0-12) with a hub r 15-35 up to z 40, a bore r 15, 8 bolt holes r 6 "
                  "on the 65 circle";
  const double smooth_body = smooth_ring_area(kFlBore, kFlOuter) * kFlT + smooth_ring_area(kFlBore, kFlHub) * (kFlTop - kFlT);
  e.components.push_back({"flange",
                          faceting_factor(kSeg) * smooth_body - kBolts * regular_polygon_area(kBolt, kSeg) * kFlT,
                          smooth_body - kBolts * M_PI * kBolt * kBolt * kFlT, kBolts, "C8: 8 bolt holes"});
  return e;
}

// ---- (d) the axisymmetric stack ----------------------------------------------------------------
std::vector<Component> build_stack() {
  return {{"shaft", "", 0, revolve_profile({{0, 0}, {10, 0}, {10, 100}, {0, 100}}, kSeg)},
          {"sleeve", "", 0, revolve_profile({{10, 20}, {16, 20}, {16, 80}, {10, 80}}, kSeg)},
          {"disc", "", 0, revolve_profile({{16, 40}, {60, 40}, {60, 60}, {16, 60}}, kSeg)}};
}

ExampleInfo info_stack() {
  ExampleInfo e;
  e.file = "stack.obj";
  e.description = "Axisymmetric stack: solid shaft r 10 touching the axis (z 0-100), sleeve r 10-16 (z 20-80), "
                  "disc r 16-60 (z 40-60)";
  const double f = faceting_factor(kSeg);
  e.components.push_back({"shaft", f * M_PI * 10 * 10 * 100, M_PI * 10 * 10 * 100, 0, "axisymmetric, touches the axis"});
  e.components.push_back({"sleeve", f * smooth_ring_area(10, 16) * 60, smooth_ring_area(10, 16) * 60, 0, "axisymmetric"});
  e.components.push_back({"disc", f * smooth_ring_area(16, 60) * 20, smooth_ring_area(16, 60) * 20, 0, "axisymmetric"});
  e.contacts = {"shaft/sleeve at r = 10 (z 20-80), sleeve/disc at r = 16 (z 40-60): same 180 divisions"};
  return e;
}

// ---- (e) five-component engine-like assembly ------------------------------------------------
// shaft r 0-20 (z 0-160); spacer r 20-35 (z 30-60); slotted disc r 20-90 (z 60-80) with 20
// rim slots (4 of every 9 divisions, r 80-90); casing r 100-110 (z 20-140) with 6 radial
// ports r 8 at z 80; flange ring r 100-125 (z 140-152, 240 facets) with 12 bolt holes r 4 on
// the 117.5 circle. Contacts: shaft/spacer, shaft/disc (r 20), spacer/disc (z 60, r 20-35),
// all on 180 divisions; casing/flange ring at z = 140: the casing's 180-gons against the flange
// ring's 240-gons — the differently tessellated contact.
constexpr double kShaftR = 20, kShaftL = 160, kSpacerR = 35, kSp0 = 30, kSp1 = 60, kDiscR = 90, kSlotR = 80,
                 kD1 = 80;
constexpr double kCasIn = 100, kCasOut = 110, kCas0 = 20, kCas1 = 140, kPortR = 8, kPortZ = 80;
constexpr double kRingOut = 125, kRing1 = 152, kRingHole = 4, kRingPitch = 117.5;
constexpr int kSlots = 20, kSlotCells = 4, kPorts = 6, kRingSeg = 240, kRingBolts = 12;

CylindricalGrid slotted_disc_grid() {
  CylindricalGrid g(kSeg, {kShaftR, kSpacerR, kSlotR, kDiscR}, {kSp1, kD1});
  g.set(0, kSeg, 0, 3, 0, 1, true);
  for (int j = 0; j < kSlots; ++j) g.set(j * kSeg / kSlots - kSlotCells / 2, kSlotCells, 2, 3, 0, 1, false);
  return g;
}

Polygon2 flange_ring_region() {
  Polygon2 r;
  r.outer = make_regular_polygon({0, 0}, kRingOut, kRingSeg);
  r.holes.push_back(make_regular_polygon({0, 0}, kCasIn, kRingSeg));
  for (int j = 0; j < kRingBolts; ++j) {
    const double t = division_angle(j, kRingBolts, M_PI / kRingBolts);
    r.holes.push_back(make_regular_polygon({kRingPitch * std::cos(t), kRingPitch * std::sin(t)}, kRingHole, kSeg));
  }
  return r;
}

std::vector<Component> build_engine5() {
  const TriangleMesh casing_body = make_annulus(kCasIn, kCasOut, kCas0, kCas1, kSeg);
  // A port: a cylinder along x through the wall, then turned to its angle.
  const Axis y_axis{{0, 0, 0}, {0, 1, 0}}, z_axis{{0, 0, 0}, {0, 0, 1}};
  // Half a facet of phase: no port vertex in the meridian plane of a casing facet edge.
  const TriangleMesh port = translate(rotate(make_cylinder(kPortR, kCasIn - 10, kCasOut + 10, kSeg, M_PI / kSeg), y_axis, M_PI / 2),
                                      {0, 0, kPortZ});
  std::vector<TriangleMesh> ports;
  for (int j = 0; j < kPorts; ++j) ports.push_back(rotate(port, z_axis, division_angle(j, kPorts, M_PI / kPorts)));
  return {{"shaft", "", 0, make_cylinder(kShaftR, 0, kShaftL, kSeg)},
          {"spacer", "", 0, make_annulus(kShaftR, kSpacerR, kSp0, kSp1, kSeg)},
          {"slotted_disc", "", 0, mesh_cylindrical_grid(slotted_disc_grid())},
          {"casing", "", 0, subtract(casing_body, merge_meshes(ports))},
          {"flange_ring", "", 0, extrude_polygon(flange_ring_region(), kCas1, kRing1)}};
}

ExampleInfo info_engine5() {
  ExampleInfo e;
  e.file = "engine5.obj";
  e.description = "Five-component engine-like assembly: shaft, spacer, disc with 20 rim slots, casing with 6 "
                  "radial ports, flange ring (240 facets) with 12 bolt holes bolted on the casing's end";
  const double f = faceting_factor(kSeg);
  e.components.push_back({"shaft", f * M_PI * kShaftR * kShaftR * kShaftL, M_PI * kShaftR * kShaftR * kShaftL, 0,
                          "axisymmetric, touches the axis"});
  e.components.push_back({"spacer", ring_area(kShaftR, kSpacerR, kSeg) * (kSp1 - kSp0),
                          smooth_ring_area(kShaftR, kSpacerR) * (kSp1 - kSp0), 0, "axisymmetric"});
  const double slot_angle = kSlotCells * 2 * M_PI / kSeg;
  e.components.push_back({"slotted_disc", slotted_disc_grid().volume(),
                          smooth_ring_area(kShaftR, kDiscR) * (kD1 - kSp1) -
                              kSlots * smooth_sector(slot_angle, kSlotR, kDiscR, kD1 - kSp1),
                          kSlots, "C20: 20 rim slots"});
  (void)faceted_sector;
  e.components.push_back({"casing", kNaN, kNaN, kPorts,
                          "C6: 6 radial ports (no closed-form volume: a faceted cylinder through a faceted wall)"});
  const double ring_faceted = (ring_area(kCasIn, kRingOut, kRingSeg) - kRingBolts * regular_polygon_area(kRingHole, kSeg)) *
                              (kRing1 - kCas1);
  const double ring_smooth = (smooth_ring_area(kCasIn, kRingOut) - kRingBolts * M_PI * kRingHole * kRingHole) *
                             (kRing1 - kCas1);
  e.components.push_back({"flange_ring", ring_faceted, ring_smooth, kRingBolts, "C12: 12 bolt holes; 240 facets"});
  e.contacts = {"shaft/spacer and shaft/slotted_disc at r = 20, spacer/slotted_disc at z = 60: 180 divisions both sides",
                "casing/flange_ring at z = 140 (r 100-110): casing 180-gons against flange ring 240-gons "
                "(differently tessellated)"};
  return e;
}

}  // namespace

std::vector<ExampleInfo> bundled_examples() {
  return {info_hub_casing(), info_discs(), info_flange(), info_stack(), info_engine5()};
}

std::vector<Component> build_example(const std::string& file) {
  if (file == "hub_casing.obj") return build_hub_casing();
  if (file == "discs_c10_c4.obj") return build_discs();
  if (file == "flange.obj") return build_flange();
  if (file == "stack.obj") return build_stack();
  if (file == "engine5.obj") return build_engine5();
  throw std::invalid_argument("unknown bundled example '" + file + "'");
}

}  // namespace symhex::models
