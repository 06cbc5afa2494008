#include "run/console_log.hpp"

#include <cstdio>
#include <memory>
#include <mutex>

#include <spdlog/sinks/base_sink.h>
#include <spdlog/spdlog.h>

namespace springbok {

namespace {

// spdlog's own sinks filter by minimum level only; this one splits by level.
class ConsoleSink final : public spdlog::sinks::base_sink<std::mutex> {
 protected:
  void sink_it_(const spdlog::details::log_msg& msg) override {
    spdlog::memory_buf_t line;
    formatter_->format(msg, line);
    std::FILE* stream = msg.level >= spdlog::level::warn ? stderr : stdout;
    std::fwrite(line.data(), 1, line.size(), stream);
    if (stream == stderr) std::fflush(stream);
  }
  void flush_() override {
    std::fflush(stdout);
    std::fflush(stderr);
  }
};

}  // namespace

void use_console_log(const std::string& prefix) {
  auto logger = std::make_shared<spdlog::logger>("springbok", std::make_shared<ConsoleSink>());
  logger->set_pattern(prefix + "%v");
  logger->flush_on(spdlog::level::info);   // progress is read as it happens, e.g. through tee
  spdlog::set_default_logger(logger);
}

}  // namespace springbok
