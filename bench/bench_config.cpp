// Device files: how long the device-side reader (parse, checksum, canonical check, Ed25519
// verify, migrate, structure, limits) and the studio-side encoder take for one semi-active file.
// Run: tools/bench.sh --benchmark_filter=Config

#include <benchmark/benchmark.h>

#include "exo/config/build_config.hpp"
#include "exo/config/codec.hpp"
#include "exo/config/config_file.hpp"
#include "exo/config/motorised_levels.hpp"
#include "exo/torque/motorised.hpp"

namespace {

using namespace exo::config;

DeviceConfig sample() {
  SemiActiveInputs in;
  in.wearer.height_m = 1.75;
  in.wearer.mass_kg = 85.0;
  const exo::torque::ParamValues p = exo::torque::MotorisedMechanism().defaults();  // = the preset
  in.mechanism = mechanismRecordOf(p);
  return makeSemiActiveConfig(in, calcMotorisedLevelTable(exo::makeWearer(in.wearer), 0.0, p),
                              "0.1.0");
}

void BM_ConfigReadAndVerify(benchmark::State& state) {
  const KeyPair k = generateKeyPair();
  const std::string text = encodeConfigFile(sample(), &k.secret_key);
  ReadOptions o;
  o.public_key = &k.public_key;
  for (auto _ : state) {
    ReadResult r = readConfigText(text, o);
    benchmark::DoNotOptimize(r);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_ConfigReadAndVerify);

void BM_ConfigEncodeAndSign(benchmark::State& state) {
  const KeyPair k = generateKeyPair();
  const DeviceConfig c = sample();
  for (auto _ : state) {
    std::string text = encodeConfigFile(c, &k.secret_key);
    benchmark::DoNotOptimize(text);
  }
}
BENCHMARK(BM_ConfigEncodeAndSign);

// The level table from core/torque's motorised model (4 curves of 1801 points + the PATA).
void BM_ConfigMotorisedLevelTable(benchmark::State& state) {
  exo::WearerSpec s;
  const exo::Wearer w = exo::makeWearer(s);
  const exo::torque::ParamValues p = exo::torque::MotorisedMechanism().defaults();
  for (auto _ : state) {
    DeviceLevelTable t = calcMotorisedLevelTable(w, 0.1, p);
    benchmark::DoNotOptimize(t);
  }
}
BENCHMARK(BM_ConfigMotorisedLevelTable);

}  // namespace
