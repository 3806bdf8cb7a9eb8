#include "eval/run_args.h"

#include <fmt/format.h>

#include <chrono>

#include "datasets/comma_list.h"

namespace handtrack::eval {

EvalOptions MakeEvalOptions(const RunArgs& args) {
  EvalOptions options;
  options.data_dir = args.data_dir;
  options.sequences = datasets::SplitCommaList(args.sequences);
  options.source_dir = args.source_dir;
  options.read.max_frames = args.max_frames;
  options.threads = args.threads;
  return options;
}

std::vector<SequencePictures> DrawRunPictures(const EvalRun& run, const EvalOptions& options,
                                              const RunArgs& args, const TrackerConfig& config) {
  PictureOptions pictures;
  pictures.near_mm = config.preprocess.near_mm;
  pictures.far_mm = config.preprocess.far_mm;
  pictures.threads = args.threads;
  const auto start = std::chrono::steady_clock::now();
  auto written = WritePictures(run, options, args.out_dir, pictures);
  fmt::print(stderr, "pictures: {} sequences drawn into {}/pictures in {:.1f} s\n", written.size(),
             args.out_dir,
             std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return written;
}

}  // namespace handtrack::eval
