// Write and read times of fragment-mass samples in each format.
// Run: build/bench/bench_mass_sample_io   (figures per format and size; items/s = masses/s)
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "shellfrag/compare/mass_sample_io.hpp"

namespace {

using shellfrag::SampleFormat;

shellfrag::MassSample sample_of_size(std::size_t n) {
  std::mt19937_64 engine(1);
  std::uniform_real_distribution<double> exponent(0.0, 6.0);
  shellfrag::MassSample s;
  s.unit = "px";
  for (std::size_t i = 0; i < n; ++i) s.masses.push_back(std::pow(10.0, exponent(engine)));
  s.total_mass = shellfrag::sum_of_masses(s.masses);
  return s;
}

std::filesystem::path path_for(SampleFormat format) {
  const char* ext = format == SampleFormat::hdf5 ? ".h5" : format == SampleFormat::csv ? ".csv" : ".txt";
  return std::filesystem::temp_directory_path() / (std::string("shellfrag-bench") + ext);
}

void write_sample(benchmark::State& state, SampleFormat format) {
  const auto sample = sample_of_size(static_cast<std::size_t>(state.range(0)));
  const auto path = path_for(format);
  for (auto _ : state) shellfrag::write_mass_sample(sample, path, format);
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
  std::filesystem::remove(path);
}

void read_sample(benchmark::State& state, SampleFormat format) {
  const auto path = path_for(format);
  shellfrag::write_mass_sample(sample_of_size(static_cast<std::size_t>(state.range(0))), path, format);
  for (auto _ : state) benchmark::DoNotOptimize(shellfrag::read_mass_sample(path));
  state.SetItemsProcessed(state.iterations() * state.range(0));
  std::filesystem::remove(path);
}

}  // namespace

BENCHMARK_CAPTURE(write_sample, hdf5, SampleFormat::hdf5)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(write_sample, text, SampleFormat::text)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(write_sample, csv, SampleFormat::csv)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(read_sample, hdf5, SampleFormat::hdf5)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(read_sample, text, SampleFormat::text)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(read_sample, csv, SampleFormat::csv)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
