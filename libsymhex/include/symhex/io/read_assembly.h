#pragma once
/// @file read_assembly.h  Reading assemblies from OBJ, OFF and STL (ASCII and binary).
///
/// Every reader throws symhex::InputError with one line `file[:line]: what` on a file it
/// cannot read (missing, empty, unknown extension, malformed or truncated content,
/// indices out of range, non-finite coordinates, an OBJ group without faces). Topology
/// and geometry (closed, manifold, oriented, ...) are checked by validate_assembly().
#include <string>
#include <string_view>
#include <vector>

#include "symhex/core/assembly.h"

namespace symhex {

/// How files are read.
struct ReadOptions {
  /// Merge vertices with bit-identical coordinates (−0 equals +0). STL is a triangle soup
  /// and is always welded; OBJ and OFF are welded too when this is true (default).
  bool weld_exact_duplicates = true;
};

/// Reads every file into one assembly: one component per file, or per OBJ `o`/`g` group,
/// or per STL `solid` block. Components are named after the group / solid, or after the
/// file stem when it has none; duplicate names get a suffix `_2`, `_3`, ... so that every
/// name is unique. Vertices are numbered from 0 within each component. Each component's
/// `source` is the path as given; `triangle_lines` holds the 1-based source line of each
/// triangle for line-based formats (OBJ, OFF, ASCII STL).
Assembly read_assembly(const std::vector<std::string>& paths, const ReadOptions& options = {});

/// Reads one file (format from the extension, case-insensitive: .obj, .off, .stl).
std::vector<Component> read_mesh_file(const std::string& path, const ReadOptions& options = {});

/// Format readers over a buffer already in memory; `source` names the file in messages
/// and in Component::source; `stem` names a component that has no group / solid name.
std::vector<Component> read_obj(std::string_view text, const std::string& source, const std::string& stem,
                                const ReadOptions& options = {});
std::vector<Component> read_off(std::string_view text, const std::string& source, const std::string& stem,
                                const ReadOptions& options = {});
/// STL, ASCII or binary: binary when the size is exactly 84 + 50·n for the count n in the
/// header (even if the header starts with "solid") unless the start is plain text with a
/// `facet` keyword; ASCII when it starts with `solid`; otherwise an error.
std::vector<Component> read_stl(std::string_view bytes, const std::string& source, const std::string& stem,
                                const ReadOptions& options = {});

}  // namespace symhex
