// Works around a double free in TetGen 1.5.0 (Debian's libtet1.5): its terminatetetgen()
// frees the mesh's memory pools and throws, then the stack-local tetgenmesh inside
// tetrahedralize() frees them again while the exception unwinds, so every TetGen error
// (self-intersection, ...) becomes a segmentation fault instead of a catchable `int`.
//
// terminatetetgen() is an inline function of tetgen.h that libtet.so emits as a weak symbol
// and calls through its PLT; this strong definition in libsymhex (searched before libtet)
// takes its place. It only throws: the tetgenmesh destructor then frees everything once.
// This file deliberately does not include tetgen.h (whose inline definition would clash);
// the signature must stay `void terminatetetgen(tetgenmesh*, int)` in the global namespace.
// tests/baseline ("a self-intersecting component") fails with a crash if this stops working.
#ifdef SYMHEX_WITH_TETGEN
class tetgenmesh;

void terminatetetgen(tetgenmesh* /*mesh*/, int code) { throw code; }
#endif

namespace symhex::detail {
// Called by run_tet_baseline so that a static libsymhex.a still links this object file.
bool link_tetgen_terminate_fix() {
#ifdef SYMHEX_WITH_TETGEN
  return true;
#else
  return false;
#endif
}
}  // namespace symhex::detail
