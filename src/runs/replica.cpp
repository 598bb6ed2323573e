#include "runs/replica.h"

#include <ctime>

namespace knudsen::runs {

namespace {
constexpr int kSlices = 200;  // progress granularity of the transient

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// Adds this thread's CPU time to the totals at every tick() and when the scope ends, by return or
// by exception: a checkpoint taken at a slice's end (or after an interruption) then holds the
// CPU spent up to that point, and a resumed run's CPU is that of the whole result.
class CpuAccount {
 public:
  CpuAccount(double& a, double* b = nullptr) : a_(a), b_(b), last_(thread_cpu_seconds()) {}
  CpuAccount(const CpuAccount&) = delete;
  CpuAccount& operator=(const CpuAccount&) = delete;
  ~CpuAccount() { tick(); }
  void tick() {
    const double now = thread_cpu_seconds();
    a_ += now - last_;
    if (b_) *b_ += now - last_;
    last_ = now;
  }

 private:
  double& a_;
  double* b_;
  double last_;
};
}  // namespace

std::uint64_t replica_seed(std::uint64_t seed, int index) {
  if (index == 0) return seed;
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(index);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

Replica::Replica(const MdConfig& c, int i)
    : index(i),
      seed(replica_seed(c.seed, i)),
      chain(c.system, seed),
      recorder(c.system.L, c.bin, c.duration / observers::ExactProfile::kMaxBatches,
               (c.observe & observers::kTrace) ? c.trace_every : 0, c.transient, c.snapshot_every,
               observers::ExpansionRecorder(c.system.N, c.system.L, c.system.d, c.system.T0,
                                            observers::GasCount::kMerge * c.system.t0(),
                                            c.duration / observers::ExactProfile::kMaxBatches),
               observers::GasCount(c.system.N, c.system.L, c.system.d, c.system.T0),
               observers::ClusterState(c.system.N, c.system.L, c.system.d)),
      transient_(c.transient),
      snapshot_at_(c.snapshot_at),
      observe_(c.observe) {
  chain.set_tc(c.tc);
  if (c.init == "homogeneous") {
    chain.init_homogeneous();
  } else {
    chain.init_cluster();
  }
}

void Replica::run_transient(const Progress& progress) {
  if (transient_done) return;
  CpuAccount cpu(cpu_seconds, &cpu_seconds_transient);
  engine::NullObserver none;
  for (int s = 1; s <= kSlices && transient_ > 0; ++s) {
    run_to(transient_ * s / kSlices, none);
    cpu.tick();
    if (progress) progress(*this);
  }
  run_to(transient_, none);
  chain.flush(none);  // flights before this point are not averaged
  at_start = chain.counters();
  fingerprint_transient = chain.fingerprint();
  transient_done = true;
}

void Replica::advance_to(double averaging, const Progress& progress) {
  CpuAccount cpu(cpu_seconds);
  // The run ends exactly where a batch does (batch_end counts from the transient's end), so that
  // batch is closed. Its slices end at the batch ends, where the recorder stops the chain anyway:
  // a slice end elsewhere would move the clock on between two events, and where a new epoch then
  // begins, i.e. the rounding of the times, would depend on how the run was sliced, which differs
  // between a run and its resumption from a checkpoint.
  const long long batches =
      static_cast<long long>(averaging / recorder.profile.batch_length() + 0.5);
  const double to = recorder.batch_end(batches);
  using observers::kExchange, observers::kProfile;
  using R = observers::Recorder;
  R::Observing<kProfile | kExchange> both{recorder};
  R::Observing<kProfile> profile{recorder};
  R::Observing<kExchange> exchange{recorder};
  R::Observing<0> neither{recorder};
  for (bool last = false; !last;) {
    const double next = recorder.batch_end(recorder.profile.batch_count() + 1);
    last = !(next < to);
    const double t = last ? to : next;
    // A profile from snapshots takes no flights.
    const unsigned flights = recorder.flights() ? kProfile : 0u;
    switch (observe_ & (flights | kExchange)) {
      case kProfile | kExchange:
        run_to(t, both);
        break;
      case kProfile:
        run_to(t, profile);
        break;
      case kExchange:
        run_to(t, exchange);
        break;
      default:
        run_to(t, neither);
    }
    cpu.tick();
    if (progress) progress(*this);
  }
}

// Checkpoints (runs/checkpoint.h).
void Replica::save(StateWriter& out) const {
  out.u64(static_cast<std::uint64_t>(index));
  out.u64(transient_done);
  out.u64(finished);
  out.u64(fingerprint_transient);
  out.f64(cpu_seconds);
  out.f64(cpu_seconds_transient);
  engine::save(out, at_start);
  chain.save(out);
  recorder.save(out);
  out.u64(configurations.size());
  for (const auto& c : configurations) {
    out.f64(c.t);
    out.f64s(c.x);
    out.f64s(c.v);
  }
}

void Replica::load(StateReader& in) {
  if (in.u64() != static_cast<std::uint64_t>(index))
    throw CorruptState("the replicas are stored in another order");
  transient_done = in.u64() != 0;
  finished = in.u64() != 0;
  fingerprint_transient = in.u64();
  cpu_seconds = in.f64();
  cpu_seconds_transient = in.f64();
  if (!(cpu_seconds >= cpu_seconds_transient && cpu_seconds_transient >= 0))
    throw CorruptState("the CPU seconds stored are not a time");
  at_start = engine::load_counters(in);
  chain.load(in);
  recorder.load(in);
  const std::uint64_t taken = in.u64();
  if (taken > snapshot_at_.size()) throw CorruptState("more configurations than requested");
  configurations.clear();
  for (std::uint64_t k = 0; k < taken; ++k) {
    Configuration c;
    c.t = in.f64();
    c.x = in.f64s(static_cast<std::size_t>(chain.size()));
    c.v = in.f64s(static_cast<std::size_t>(chain.size()));
    configurations.push_back(std::move(c));
  }
}

Replica run_md(const MdConfig& config, int index) {
  Replica r(config, index);
  r.run_transient();
  r.advance_to(config.duration);
  return r;
}

}  // namespace knudsen::runs
