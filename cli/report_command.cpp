#include "cli/report_command.hpp"

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/child_process.hpp"
#include "cli/run_file_arguments.hpp"
#include "cli/source_tree.hpp"
#include "core/error_text.hpp"
#include "io/output_paths.hpp"
#include "io/run_file.hpp"


namespace springbok {

namespace {

namespace fs = std::filesystem;

struct ReportOptions {
  std::vector<std::string> files;
  std::string out;
  bool video = true;
};

// The champion of `run` rendered by `springbok render` into DIR; the
// file's name inside DIR, or "" (said why) when it could not be made.
std::string champion_video(const std::string& run, const fs::path& dir) {
  const std::string name = "champion.mp4";
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  std::cerr << "springbok report: rendering the champion of " << run << "\n";
  if (run_child({self, "render", run, "--out", (dir / name).string(), "--follow"}, "springbok report") == 0)
    return name;
  std::cerr << "springbok report: no video (`springbok render` failed above; bash viewer/install.sh installs "
               "what it needs); the charts are written\n";
  return "";
}

// The file whose champion the video shows: the first run's, and for a split
// run the job's whose champion ranks highest among its jobs.
std::string champion_file(const std::vector<std::string>& runs, const std::vector<RunRecord>& records) {
  std::size_t best = 0;
  const RunRecord& first = records[0];
  if (first.group.count > 1)
    for (std::size_t k = 1; k < records.size(); ++k)
      if (records[k].run_id == first.run_id && records[k].group.count == first.group.count &&
          ranks_above(records[k].archipelago.champion, records[best].archipelago.champion))
        best = k;
  return runs[best];
}

int report(const ReportOptions& o) {
  std::vector<std::string> runs;
  std::vector<RunRecord> records;
  try {
    runs = run_files_among(o.files);
    for (const std::string& run : runs) {
      records.push_back(read_run_file(run));
      read_checkpoint(records.back());   // refused here, by name
    }
    make_output_folder("--out", o.out);
  } catch (const std::exception& e) {
    std::cerr << "springbok report: " << error_text(e) << "\n";
    return 2;
  }
  const fs::path dir(o.out);
  const std::string video = o.video ? champion_video(champion_file(runs, records), dir) : "";
  std::vector<std::string> words{"/usr/bin/python3",
                                 (source_tree() / "run" / "report_runs.py").string(),
                                 "--out", dir.string()};
  if (!video.empty()) words.insert(words.end(), {"--video", video});
  words.insert(words.end(), runs.begin(), runs.end());
  if (run_child(words, "springbok report") != 0) {
    std::cerr << "springbok report: the charts failed (they need Debian's python3-matplotlib and python3-h5py)\n";
    return 1;
  }
  std::cout << "report " << (dir / "index.html").string() << " (" << runs.size() << " run file"
            << (runs.size() == 1 ? "" : "s") << ")\n";
  return 0;
}

}  // namespace

void add_report_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<ReportOptions>();
  CLI::App* cmd = app.add_subcommand("report", "Charts and an index.html of run files (evolve --out): fitness, "
                                               "every evaluation, diversity, migrations, the champion's video");
  cmd->add_option("files", options->files, "Run files (their histories among them are skipped)")->required();
  cmd->add_option("--out", options->out, "Folder to write the report into")->required();
  cmd->add_flag("!--no-video", options->video, "Skip the champion's video");
  cmd->callback([options, &exit_code] { exit_code = report(*options); });
}

}  // namespace springbok
