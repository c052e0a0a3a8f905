// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Headless chromium driven over the DevTools protocol on a pipe (--remote-debugging-pipe: chromium reads commands
// on its file descriptor 3 and writes answers and events on 4, each message JSON ended by a NUL byte). Used for
// what --dump-dom cannot wait for: a page that measures itself over several seconds of animation frames and
// says when it is done. POSIX only (fork, exec, pipes, poll), like the rest of the browser test.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace mrs::testing {

class DevToolsPipe {
 public:
  // Starts `chromium` with `arguments` (the URL last) plus --remote-debugging-pipe; its standard error goes to
  // `log_path`.
  DevToolsPipe(const std::string& chromium, std::vector<std::string> arguments, const std::string& log_path) {
    int to_browser[2];
    int from_browser[2];
    if (::pipe2(to_browser, O_CLOEXEC) != 0 || ::pipe2(from_browser, O_CLOEXEC) != 0) return;
    ::signal(SIGPIPE, SIG_IGN);  // a browser gone away shows as a failed write, not as the test's death
    arguments.insert(arguments.begin(), "--remote-debugging-pipe");
    arguments.insert(arguments.begin(), chromium);
    pid_ = ::fork();
    if (pid_ == 0) {
      // Above 9 first, so that putting them on 3 and 4 cannot close one another; dup2 clears close-on-exec.
      const int in = ::fcntl(to_browser[0], F_DUPFD, 10);
      const int out = ::fcntl(from_browser[1], F_DUPFD, 10);
      ::dup2(in, 3);
      ::dup2(out, 4);
      const int log = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int null = ::open("/dev/null", O_RDWR);
      ::dup2(null, 0);
      ::dup2(null, 1);
      ::dup2(log, 2);
      std::vector<char*> argv;
      for (std::string& argument : arguments) argv.push_back(argument.data());
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    ::close(to_browser[0]);
    ::close(from_browser[1]);
    write_ = to_browser[1];
    read_ = from_browser[0];
  }
  DevToolsPipe(const DevToolsPipe&) = delete;
  DevToolsPipe& operator=(const DevToolsPipe&) = delete;
  ~DevToolsPipe() {
    if (pid_ > 0) {
      send("Browser.close", nlohmann::json::object());
      ::close(write_);
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      int status = 0;
      while (::waitpid(pid_, &status, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() > deadline) {
          ::kill(pid_, SIGKILL);
          ::waitpid(pid_, &status, 0);
          break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    }
    if (read_ >= 0) ::close(read_);
  }

  // Attaches to the page and evaluates `expression` there every 200 ms until it gives a string, which is
  // returned; nothing when `seconds` pass first or the browser goes away.
  std::optional<std::string> poll_page(const std::string& expression, int seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
    std::string target;  // the page may not be there yet when the browser first answers
    while (target.empty() && std::chrono::steady_clock::now() < deadline) {
      const auto targets = call("Target.getTargets", nlohmann::json::object(), "", deadline);
      if (!targets) return std::nullopt;
      for (const auto& info : targets->value("targetInfos", nlohmann::json::array()))
        if (info.value("type", "") == "page") target = info.value("targetId", "");
      if (target.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    if (target.empty()) return std::nullopt;
    const auto attached = call("Target.attachToTarget", {{"targetId", target}, {"flatten", true}}, "", deadline);
    if (!attached || !attached->contains("sessionId")) return std::nullopt;
    const std::string session = attached->at("sessionId").get<std::string>();
    while (std::chrono::steady_clock::now() < deadline) {
      const auto answer =
          call("Runtime.evaluate", {{"expression", expression}, {"returnByValue", true}}, session, deadline);
      if (!answer) return std::nullopt;
      const nlohmann::json value = answer->value("result", nlohmann::json::object()).value("value", nlohmann::json());
      if (value.is_string()) return value.get<std::string>();
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    return std::nullopt;
  }

 private:
  int send(const std::string& method, const nlohmann::json& params, const std::string& session = "") {
    nlohmann::json message = {{"id", ++last_id_}, {"method", method}, {"params", params}};
    if (!session.empty()) message["sessionId"] = session;
    const std::string text = message.dump() + '\0';
    for (std::size_t at = 0; at < text.size();) {
      const ssize_t wrote = ::write(write_, text.data() + at, text.size() - at);
      if (wrote <= 0) return -1;
      at += static_cast<std::size_t>(wrote);
    }
    return last_id_;
  }

  // Sends a command and reads messages (events are skipped) until its answer; its "result", or nothing.
  std::optional<nlohmann::json> call(const std::string& method, const nlohmann::json& params,
                                     const std::string& session, std::chrono::steady_clock::time_point deadline) {
    if (pid_ <= 0) return std::nullopt;
    const int id = send(method, params, session);
    if (id < 0) return std::nullopt;
    for (;;) {
      for (std::size_t end; (end = buffer_.find('\0')) != std::string::npos;) {
        const nlohmann::json message = nlohmann::json::parse(buffer_.substr(0, end), nullptr, false);
        buffer_.erase(0, end + 1);
        if (message.is_object() && message.value("id", -1) == id)
          return message.contains("result") ? std::optional(message.at("result")) : std::nullopt;
      }
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return std::nullopt;
      pollfd ready = {read_, POLLIN, 0};
      if (::poll(&ready, 1, static_cast<int>(left.count())) <= 0) return std::nullopt;
      char chunk[65536];
      const ssize_t got = ::read(read_, chunk, sizeof chunk);
      if (got <= 0) return std::nullopt;
      buffer_.append(chunk, static_cast<std::size_t>(got));
    }
  }

  pid_t pid_ = -1;
  int write_ = -1;
  int read_ = -1;
  int last_id_ = 0;
  std::string buffer_;
};

}  // namespace mrs::testing
