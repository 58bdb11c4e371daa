#include "front_stages.h"

#include "meridian_report.h"
#include "symhex/meridian/make_meridian_inputs.h"

namespace symhex::cli {

FrontOptions front_options_from_args(const Args& args) {
  FrontOptions options;
  if (axis_given(args)) options.axis = axis_from_args(args);
  options.classify = classify_options_from_args(args);
  return options;
}

FrontStages run_front_stages(const Args& args, const FrontOptions& options, Timings& timings, Progress& progress) {
  LoadedInput input = timings.measure("read", [&] { return load_input(args); });
  ClassifyResult cls = timings.measure("classify", [&] {
    return classify_assembly(input.assembly, options.axis, options.classify,
                             [&](const std::string& s, double f) { progress(s, f); });
  });
  MeridianArrangement m = timings.measure("meridian", [&] {
    return build_meridian_arrangement(input.assembly, cls.axis, make_meridian_inputs(cls));
  });
  return FrontStages{std::move(input), std::move(cls), std::move(m)};
}

}  // namespace symhex::cli
