#include "cli/replay_command.hpp"

#include <bit>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <spdlog/fmt/fmt.h>

#include "body/evaluator.hpp"
#include "body/genome_space.hpp"
#include "cli/number_checks.hpp"
#include "cli/simulate_command.hpp"
#include "core/error_text.hpp"
#include "io/file_format.hpp"
#include "io/output_paths.hpp"
#include "io/run_file.hpp"
#include "run/champion_scene.hpp"

namespace springbok {

namespace {

struct ReplayOptions {
  std::string file;
  bool champion = false;
  std::string id;
  std::string out;
  int threads = 0;
};

// "value (0x bits)": two doubles that print alike may differ in their bits
std::string exact(double v) { return fmt::format("{:.17g} (0x{:016x})", v, std::bit_cast<std::uint64_t>(v)); }

bool same_bits(const Fitness& a, const Fitness& b) {
  return a.valid == b.valid && std::bit_cast<std::uint64_t>(a.value) == std::bit_cast<std::uint64_t>(b.value) &&
         std::bit_cast<std::uint64_t>(a.distance) == std::bit_cast<std::uint64_t>(b.distance) && a.cause == b.cause;
}

std::string describe(const Fitness& f, const char* unit) {
  if (!f.valid) return "invalid (" + f.cause + ")";
  return exact(f.value) + " " + unit + ", distance " + exact(f.distance) + " m";
}

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// replay --out RUN.h5 writes the scene it simulates beside it: RUN.toml
std::string scene_beside(const std::string& trajectory) {
  return std::filesystem::path(trajectory).replace_extension(".toml").string();
}

// The individual to replay: --id's, else the champion.
IndividualId chosen_id(const ReplayOptions& o, const RunRecord& record) {
  if (!o.id.empty()) {
    if (const auto id = parse_id_name(o.id)) return *id;
    throw BadInput("--id " + o.id + ": not an individual's name (such as i0.g3.n5)");
  }
  if (!record.archipelago.has_champion) throw BadInput(o.file + ": the run has no champion yet");
  return record.archipelago.champion.id;
}

int replay(const ReplayOptions& o) {
  RunRecord record;
  EvaluationRecord recorded;
  try {
    record = read_run_file(o.file);
    if (!o.out.empty()) {
      check_output_path({"--out", o.out, kTrajectoryFormat});
      check_output_path({"--out", scene_beside(o.out)});
    }
    const IndividualId id = chosen_id(o, record);
    const auto found = find_evaluation(record.history_file, record.run_id, id, record.history);
    if (!found)
      throw BadInput(o.file + ": its history (" + record.history_file + ") has no evaluation of " + id_name(id));
    recorded = *found;
  } catch (const RunFileError& e) {
    std::cerr << "springbok replay: " << error_text(e) << "\n";
    return 2;
  } catch (const BadInput& e) {
    std::cerr << "springbok replay: " << error_text(e) << "\n";
    return 2;
  } catch (const OutputPathError& e) {
    std::cerr << "springbok replay: " << error_text(e) << "\n";
    return 2;
  }
  const EvolutionConfig& config = record.config;
  const auto space = make_genome_space(config.genome, config.body, config.physics);
  const Individual& ind = recorded.individual;
  LocalEvaluator evaluator(*space, config.fitness, {.threads = o.threads});
  const Candidate candidate{ind.id, ind.genome};
  const Fitness replayed = evaluator.evaluate({&candidate, 1}).at(0).fitness;
  const char* unit = fitness_unit(config.fitness);
  std::cout << fmt::format("{} of {} (generation {}, island {}), evaluated on rank {}\n", id_name(ind.id), o.file,
                           split_id(ind.id).generation, split_id(ind.id).island, recorded.worker);
  std::cout << "  recorded: " << describe(ind.fitness, unit) << "\n";
  std::cout << "  replayed: " << describe(replayed, unit) << "\n";
  const bool same = same_bits(ind.fitness, replayed);
  std::cout << (same ? "  the same, bit for bit\n" : "  DIFFERENT: this build does not reproduce the run\n");
  if (!o.out.empty()) {
    SimulateOptions simulate;
    simulate.scene_path = scene_beside(o.out);
    simulate.out = o.out;
    write_champion_scene(simulate.scene_path, config, *space, ind);
    if (run_simulate(simulate) != 0) {
      std::cerr << "springbok replay: the trajectory " << o.out << " was not written\n";
      return 1;
    }
    std::cout << "  trajectory " << o.out << " (scene " << simulate.scene_path << ")\n";
  }
  return same ? 0 : 1;
}

}  // namespace

void add_replay_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<ReplayOptions>();
  CLI::App* cmd = app.add_subcommand(
      "replay", "Re-simulate one individual of a run file from its recorded genome and check its fitness bit for bit");
  cmd->add_option("file", options->file, "Run file (evolve --out)")->required();
  auto* champion = cmd->add_flag("--champion", options->champion, "The run's champion (the default)");
  cmd->add_option("--id", options->id, "The individual of this name (i<island>.g<generation>.n<index>)")
      ->excludes(champion);
  cmd->add_option("--out", options->out, "Write its trajectory (HDF5, for view and render) and its scene beside it");
  cmd->add_option("--threads", options->threads, "Threads (0: OpenMP's default); the fitness does not depend on it")
      ->check(non_negative());
  cmd->callback([options, &exit_code] { exit_code = replay(*options); });
}

}  // namespace springbok
