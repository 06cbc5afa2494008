// `springbok evolve` with a fault planted in the workers, for the tests of
// what the master does when a worker throws, fails or dies. The fault comes
// from SPRINGBOK_TEST_FAULT:
//   throw-on-rank:R        rank R throws on every request it gets
//   throw-on-individual:N  every worker throws on a request holding individual
//                          index N of generation 1 on island 0
//   setup-fails-on-rank:R  rank R cannot set up
//   exit-on-rank:R:K       rank R dies (exit code 3) on its K-th request
//   kill-on-rank:R:K       rank R is killed (SIGKILL) on its K-th request
//   slow-on-rank:R:MS      rank R takes MS milliseconds longer over every request
//   hang-on-rank:R:K       rank R never returns from its K-th request (it sleeps)
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>

#include "cli/evolve_command.hpp"

namespace {

using springbok::worker::BatchFunction;
using springbok::worker::BatchFunctionFactory;

BatchFunctionFactory faulty(const std::string& fault) {
  const BatchFunctionFactory simulate = springbok::worker::simulate_batches();
  const auto colon = fault.find(':');
  const std::string kind = fault.substr(0, colon);
  const std::string args = colon == std::string::npos ? "" : fault.substr(colon + 1);
  return [=](const springbok::EvaluationConfig& config, int rank) -> BatchFunction {
    if (kind == "setup-fails-on-rank" && rank == std::stoi(args))
      throw std::runtime_error("planted setup failure");
    BatchFunction real = simulate(config, rank);
    auto requests = std::make_shared<int>(0);
    return [=](std::span<const springbok::Candidate> batch) {
      ++*requests;
      if (kind == "throw-on-rank" && rank == std::stoi(args)) throw std::runtime_error("planted fault");
      if (kind == "throw-on-individual")
        for (const auto& c : batch)
          if (c.id == springbok::make_id(0, 1, static_cast<std::uint32_t>(std::stoi(args))))
            throw std::runtime_error("planted fault for one individual");
      if (kind == "slow-on-rank") {
        const auto second = args.find(':');
        if (rank == std::stoi(args.substr(0, second)))
          std::this_thread::sleep_for(std::chrono::milliseconds(std::stoi(args.substr(second + 1))));
      }
      const auto second = args.find(':');
      const bool on_this_request =
          second != std::string::npos && rank == std::stoi(args.substr(0, second)) &&
          *requests == std::stoi(args.substr(second + 1));
      if (kind == "exit-on-rank" && on_this_request) {
        std::fprintf(stderr, "rank %d: planted exit\n", rank);
        std::_Exit(3);
      }
      if (kind == "kill-on-rank" && on_this_request) {
        std::fprintf(stderr, "rank %d: planted SIGKILL\n", rank);
        std::raise(SIGKILL);
      }
      if (kind == "hang-on-rank" && on_this_request) {
        std::fprintf(stderr, "rank %d: planted hang\n", rank);
        for (;;) std::this_thread::sleep_for(std::chrono::hours(1));
      }
      return real(batch);
    };
  };
}

}  // namespace

int main(int argc, char** argv) {
  const char* fault = std::getenv("SPRINGBOK_TEST_FAULT");
  CLI::App app{"springbok evolve with a planted worker fault"};
  app.require_subcommand(1);
  int exit_code = 0;
  springbok::add_evolve_command(app, exit_code, faulty(fault ? fault : ""));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return exit_code;
}
