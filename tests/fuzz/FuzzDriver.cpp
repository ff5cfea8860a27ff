// main() for the retrace_fuzz_* targets when they are not linked with libFuzzer: runs every seed
// given on the command line (files, or folders read recursively), then mutates them
// deterministically (FuzzMutator) for -runs=N inputs or -max_total_time=S seconds, whichever
// comes first. It accepts libFuzzer's flags so the same command lines work with both; see
// docs/fuzzing.md. An input that crashes is written to <artifact_prefix>crash-<hash> first, one
// that runs longer than -timeout=S to <artifact_prefix>timeout-<hash> (exit 70).
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/fuzz/FuzzMutator.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
extern "C" __attribute__((weak)) int LLVMFuzzerInitialize(int* argc, char*** argv);
// Called by ASan and UBSan just before they end the process on an error they found.
extern "C" __attribute__((weak)) void __sanitizer_set_death_callback(void (*callback)());

namespace {

using retrace::fuzz::Bytes;

struct Options {
  long long runs = -1;        ///< mutated inputs after the seeds; -1: until the time is up
  double maxTotalTime_s = 0;  ///< 0: no time limit
  std::uint64_t seed = 1;
  std::size_t maxLength = 128 * 1024;
  std::string artifactPrefix = "./";
  std::vector<std::string> inputs;
};

// The input being run, for the crash handlers (which may only use async-signal-safe calls).
const std::uint8_t* g_current = nullptr;
std::size_t g_currentSize = 0;
char g_artifactPrefix[4096] = "./";
volatile sig_atomic_t g_written = 0;

/// Writes the input being run to <artifact_prefix><kind>-<hash>.
void writeCurrentInput(const char* kind) {
  if (g_written || !g_current) return;
  g_written = 1;
  std::uint64_t hash = 1469598103934665603ull;  // FNV-1a, so equal inputs get equal names
  for (std::size_t i = 0; i < g_currentSize; ++i) hash = (hash ^ g_current[i]) * 1099511628211ull;
  char path[4200];
  std::size_t n = 0;
  for (const char* p = g_artifactPrefix; *p && n < 4096; ++p) path[n++] = *p;
  for (const char* p = kind; *p; ++p) path[n++] = *p;
  path[n++] = '-';
  for (int shift = 60; shift >= 0; shift -= 4) path[n++] = "0123456789abcdef"[(hash >> shift) & 15];
  path[n] = '\0';
  const int fd = ::open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return;
  std::size_t done = 0;
  while (done < g_currentSize) {
    const ssize_t w = ::write(fd, g_current + done, g_currentSize - done);
    if (w <= 0) break;
    done += std::size_t(w);
  }
  ::close(fd);
  const char note[] = "\nretrace_fuzz: the input is in ";
  (void)!::write(2, note, sizeof note - 1);
  (void)!::write(2, path, n);
  (void)!::write(2, "\n", 1);
}

void writeCrash() { writeCurrentInput("crash"); }

void onFatalSignal(int signal) {
  writeCrash();
  ::signal(signal, SIG_DFL);
  ::raise(signal);
}

void onTimeout(int) {
  const char note[] = "\nretrace_fuzz: an input ran longer than -timeout\n";
  (void)!::write(2, note, sizeof note - 1);
  writeCurrentInput("timeout");
  ::_exit(70);
}

bool flagValue(const char* arg, const char* name, const char** value) {
  const std::size_t n = std::strlen(name);
  if (std::strncmp(arg, name, n) != 0 || arg[n] != '=') return false;
  *value = arg + n + 1;
  return true;
}

Options parseOptions(int argc, char** argv, unsigned* timeout_s) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    const char* v = nullptr;
    if (flagValue(a, "-runs", &v)) {
      o.runs = std::atoll(v);
    } else if (flagValue(a, "-max_total_time", &v)) {
      o.maxTotalTime_s = std::atof(v);
    } else if (flagValue(a, "-seed", &v)) {
      o.seed = std::strtoull(v, nullptr, 10);
    } else if (flagValue(a, "-max_len", &v)) {
      o.maxLength = std::size_t(std::max(1ll, std::atoll(v)));
    } else if (flagValue(a, "-artifact_prefix", &v)) {
      o.artifactPrefix = v;
    } else if (flagValue(a, "-timeout", &v)) {
      *timeout_s = unsigned(std::max(0, std::atoi(v)));
    } else if (a[0] == '-') {
      std::fprintf(stderr, "retrace_fuzz: ignoring the libFuzzer flag %s\n", a);
    } else {
      o.inputs.emplace_back(a);
    }
  }
  return o;
}

Bytes readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// The seed files: each file given, and every regular file below each folder given, sorted so
/// that runs are reproducible.
std::vector<Bytes> loadSeeds(const std::vector<std::string>& inputs, std::size_t* files) {
  std::vector<std::filesystem::path> paths;
  for (const std::string& input : inputs) {
    std::error_code ec;
    if (std::filesystem::is_directory(input, ec)) {
      for (const auto& entry : std::filesystem::recursive_directory_iterator(input, ec))
        if (entry.is_regular_file()) paths.push_back(entry.path());
    } else if (std::filesystem::is_regular_file(input, ec)) {
      paths.emplace_back(input);
    } else {
      std::fprintf(stderr, "retrace_fuzz: no such seed file or folder (skipped): %s\n",
                   input.c_str());
    }
  }
  std::sort(paths.begin(), paths.end());
  std::vector<Bytes> seeds;
  for (const auto& p : paths) seeds.push_back(readFile(p));
  *files = paths.size();
  return seeds;
}

void runOne(const Bytes& input) {
  // A copy of exactly the input's size, so that ASan sees reads past its end.
  std::uint8_t* copy = new std::uint8_t[std::max<std::size_t>(input.size(), 1)];
  std::copy(input.begin(), input.end(), copy);
  g_current = copy;
  g_currentSize = input.size();
  LLVMFuzzerTestOneInput(copy, input.size());
  g_current = nullptr;
  delete[] copy;
}

}  // namespace

int main(int argc, char** argv) {
  if (LLVMFuzzerInitialize) LLVMFuzzerInitialize(&argc, &argv);
  unsigned timeout_s = 0;
  const Options options = parseOptions(argc, argv, &timeout_s);
  std::snprintf(g_artifactPrefix, sizeof g_artifactPrefix, "%s", options.artifactPrefix.c_str());
  if (__sanitizer_set_death_callback) {
    __sanitizer_set_death_callback(writeCrash);
  } else {
    for (int s : {SIGSEGV, SIGBUS, SIGILL, SIGFPE}) ::signal(s, onFatalSignal);
  }
  ::signal(SIGABRT, onFatalSignal);
  ::signal(SIGALRM, onTimeout);

  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  std::size_t files = 0;
  std::vector<Bytes> pool = loadSeeds(options.inputs, &files);
  for (const Bytes& seed : pool) {
    if (timeout_s) ::alarm(timeout_s);
    runOne(seed);
  }
  ::alarm(0);
  std::fprintf(stderr, "retrace_fuzz: ran %zu seed files\n", files);
  if (pool.empty()) pool.emplace_back();

  // Without coverage feedback, every 16th mutant joins a bounded pool, so mutations compound.
  retrace::fuzz::FuzzMutator mutator(options.seed, options.maxLength);
  const std::size_t seedCount = pool.size();
  const std::size_t poolLimit = seedCount + 256;
  long long done = 0;
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  while (options.runs < 0 ? options.maxTotalTime_s > 0 : done < options.runs) {
    if (options.maxTotalTime_s > 0 && elapsed() >= options.maxTotalTime_s) break;
    const Bytes& base = pool[mutator.below(pool.size())];
    const Bytes& other = pool[mutator.below(pool.size())];
    Bytes input = mutator.mutate(base, other);
    if (timeout_s) ::alarm(timeout_s);
    runOne(input);
    ++done;
    if (done % 16 == 0) {
      if (pool.size() < poolLimit)
        pool.push_back(std::move(input));
      else
        pool[seedCount + mutator.below(poolLimit - seedCount)] = std::move(input);
    }
  }
  ::alarm(0);
  const double seconds = elapsed();
  std::fprintf(stderr, "retrace_fuzz: Done %lld mutated runs (seed %llu) in %.1f s: %.0f runs/s\n",
               done, static_cast<unsigned long long>(options.seed), seconds,
               seconds > 0 ? double(done) / seconds : 0.0);
  return 0;
}
