#include "runs/md_run.h"

#include <chrono>

namespace knudsen::runs {

MdRun run_md(const MdConfig& c, const Progress& progress) {
  const auto t_start = std::chrono::steady_clock::now();
  const double batch = c.duration / observers::ExactProfile::kMaxBatches;
  MdRun run{engine::Chain(c.system, c.seed),
            observers::Recorder(c.system.L, c.bin, batch, c.trace_every, c.transient),
            {},
            0};
  if (c.init == "homogeneous") {
    run.chain.init_homogeneous();
  } else {
    run.chain.init_cluster();
  }
  auto report = [&](double fraction) {
    run.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    if (progress) progress(fraction, run);
  };
  // The run is advanced in slices so that progress can be reported; a slice ends between two
  // events and does not change the trajectory.
  constexpr int kSlices = 200;
  const double total = c.transient + c.duration;
  engine::NullObserver none;
  for (int s = 1; s <= kSlices; ++s) {
    run.chain.run_until(c.transient * s / kSlices, none);
    report(run.chain.time() / total);
  }
  run.chain.flush(none);  // flights before this point are not averaged
  run.at_start = run.chain.counters();
  // The last slice ends exactly where the last batch does, so that batch is closed.
  const double t_final = run.recorder.batch_end(observers::ExactProfile::kMaxBatches);
  for (int s = 1; s <= kSlices; ++s) {
    run.chain.run_until(s == kSlices ? t_final : c.transient + c.duration * s / kSlices, run.recorder);
    report(run.chain.time() / total);
  }
  report(1.0);
  return run;
}

}  // namespace knudsen::runs
