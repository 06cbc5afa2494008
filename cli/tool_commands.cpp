#include "cli/tool_commands.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/number_checks.hpp"
#include "cli/source_tree.hpp"
#include "cli/tool_input.hpp"
#include "core/error_text.hpp"
#include "io/output_paths.hpp"


namespace springbok {

namespace {

// $SPRINGBOK_VIEWER_DIR when set (a relocated copy), else viewer/ in the source
// tree this binary was built from.
std::filesystem::path viewer_dir() {
  if (const char* dir = std::getenv("SPRINGBOK_VIEWER_DIR"); dir && *dir) return dir;
  return source_tree() / "viewer";
}

// Runs `bash launch.sh TOOL ARGS...` in place of this process; returns only
// when that fails. Through bash, so a checkout without exec bits still works.
int exec_launcher(const std::string& tool, const std::vector<std::string>& args) {
  const std::string launcher = (viewer_dir() / "launch.sh").string();
  if (!std::filesystem::exists(launcher)) {
    std::cerr << "springbok " << tool << ": " << launcher
              << " not found (set SPRINGBOK_VIEWER_DIR to the viewer directory)\n";
    return 1;
  }
  std::vector<std::string> words{"bash", launcher, tool};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  std::cout.flush();
  ::execvp("bash", argv.data());
  std::cerr << "springbok " << tool << ": cannot run bash " << launcher << ": " << std::strerror(errno) << "\n";
  return 1;
}

// One subcommand: a trajectory plus options that are handed on to the tool
// only when given, so the defaults live in one place, the tool itself.
class ToolCommand {
 public:
  ToolCommand(CLI::App& app, std::string tool, const std::string& description)
      : tool_(std::move(tool)), sub_(app.add_subcommand(tool_, description)) {
    sub_->add_option("trajectory", trajectory_,
                     "HDF5 trajectory from `springbok simulate --out`, or a run file from `springbok evolve --out` "
                     "(its champion, re-simulated)")
        ->required()
        ->check(CLI::ExistingFile);
  }

  CLI::Option* value(const std::string& name, const std::string& description) {
    auto& slot = values_.emplace_back(nullptr, std::make_unique<std::string>());
    slot.first = sub_->add_option(name, *slot.second, description);
    return slot.first;
  }

  // A file the tool writes: checked before the tool starts (rendering takes a while).
  CLI::Option* output(const std::string& name, const std::string& description) {
    CLI::Option* option = value(name, description);
    outputs_.push_back(values_.size() - 1);
    return option;
  }

  void flag(const std::string& name, const std::string& description) {
    flags_.push_back(sub_->add_flag(name, description));
  }

  // The callback owns the command, and the app owns the callback: the option
  // storage lives exactly as long as the app that writes into it.
  static void on_run(std::shared_ptr<ToolCommand> command, int& exit_code) {
    CLI::App* sub = command->sub_;
    sub->callback([command = std::move(command), &exit_code] {
      std::vector<std::string> args;
      try {
        args = command->arguments();
      } catch (const std::exception& e) {
        std::cerr << "springbok " << command->tool_ << ": " << error_text(e) << "\n";
        const bool bad_input = dynamic_cast<const ToolInputError*>(&e) || dynamic_cast<const OutputPathError*>(&e);
        exit_code = bad_input ? 2 : 1;
        return;
      }
      exit_code = exec_launcher(command->tool_, args);
    });
  }

 private:
  std::vector<std::string> arguments() const {
    for (const std::size_t i : outputs_) check_output_path({values_[i].first->get_name().c_str(), *values_[i].second});
    std::vector<std::string> args{trajectory_for_tool(tool_, trajectory_)};
    for (const auto& [option, text] : values_) {
      if (option->count() == 0) continue;
      args.push_back(option->get_name());
      args.push_back(*text);
    }
    for (const CLI::Option* option : flags_) {
      if (option->count() > 0) args.push_back(option->get_name());
    }
    return args;
  }

  std::string tool_;
  CLI::App* sub_;
  std::string trajectory_;
  std::vector<std::pair<CLI::Option*, std::unique_ptr<std::string>>> values_;
  std::vector<CLI::Option*> flags_;
  std::vector<std::size_t> outputs_;   // of values_
};

const CLI::Validator kSize = CLI::Validator(
    [](const std::string& s) {
      const auto x = s.find('x');
      const bool ok = x != std::string::npos && x > 0 && x + 1 < s.size() &&
                      s.find_first_not_of("0123456789x") == std::string::npos && s.find('x', x + 1) == std::string::npos;
      return ok ? std::string() : "expected WxH in pixels, e.g. 1280x720, got " + s;
    },
    "");

}  // namespace

void add_tool_commands(CLI::App& app, int& exit_code) {
  auto view = std::make_shared<ToolCommand>(
      app, "view", "Serve the 3D viewer for a trajectory on 127.0.0.1 and print its address");
  view->value("--port", "Port to listen on (default 0: any free port)")->type_name("INT")->check(CLI::Range(0, 65535));
  ToolCommand::on_run(std::move(view), exit_code);

  auto render = std::make_shared<ToolCommand>(
      app, "render", "Render a trajectory to a video (.mp4, .gif) or a picture (.png) in headless Chromium");
  render->output("--out", "Output file: .mp4, .gif or .png")->type_name("FILE")->required();
  render->value("--fps", "Output frames per second (default 30)")->type_name("FLOAT")->check(positive());
  render->value("--speed", "Simulated seconds per second of video (default 1)")->type_name("FLOAT")->check(positive());
  render->value("--start", "First simulated time [s] (default: the start)")->type_name("FLOAT")->check(CLI::Number);
  render->value("--end", "Last simulated time [s] (default: the end)")->type_name("FLOAT")->check(CLI::Number);
  render->value("--time", "For .png: the simulated time shown [s] (default: the end)")->type_name("FLOAT")->check(CLI::Number);
  render->value("--size", "Picture size in pixels (default 1280x720)")->type_name("WxH")->check(kSize);
  render->value("--color", "Spring colours: stress (default) or material")
      ->type_name("MODE")
      ->check(CLI::IsMember({"stress", "material"}));
  render->flag("--no-faces", "Springs and masses only, no exterior faces");
  render->flag("--forces", "Draw the ground reaction forces");
  render->flag("--no-trail", "Hide the centre-of-mass trail");
  render->flag("--follow", "Keep the camera on the centre of mass");
  render->flag("--ui", "Keep the viewer's controls in the picture");
  ToolCommand::on_run(std::move(render), exit_code);

  auto plot = std::make_shared<ToolCommand>(
      app, "plot", "Plot every energy term and the energy ledger of a trajectory against time");
  plot->output("--out", "Image to write (.png, .pdf or .svg)")->type_name("FILE")->required();
  plot->value("--size", "Image size in pixels (default 1200x800)")->type_name("WxH")->check(kSize);
  ToolCommand::on_run(std::move(plot), exit_code);
}

}  // namespace springbok
