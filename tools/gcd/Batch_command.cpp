// gcd batch DIR -o OUT [--jobs N]: every mesh of a folder, each decomposed by `gcd decompose`
// in a child process of its own, so that a crash, a hang or a run out of memory costs
// that mesh only.
//
// Resumable: a mesh is finished once its record is in OUT/.gcd-batch/ (written after the
// child's PREFIX.json, which `gcd decompose` writes last and atomically). A mesh whose JSON
// is there without its record (the batch was killed between the two) gets its record
// from the JSON; a mesh with neither is run again, whatever half of its files exists.
// OUT/manifest.csv is written again, atomically, after every mesh, from the records read
// once at start and kept since.

#include "Atomic_file.h"
#include "Commands.h"
#include "Decomposition_options.h"
#include "Exit_codes.h"
#include "Progress_bar.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

namespace gcd_tool {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

struct Batch_arguments
{
  std::string folder;
  std::string output;
  unsigned int jobs = 1;
  unsigned int timeout = 0;  // seconds per mesh, 0 for none
  Decomposition_options options;
};

struct Mesh_job
{
  std::string name;  // the outputs' prefix in OUT, and the manifest's key
  fs::path input;
};

struct Running_job
{
  Mesh_job job;
  std::chrono::steady_clock::time_point start;
};

bool is_mesh_file(const fs::path& path)
{
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  return extension == ".off" || extension == ".obj" || extension == ".ply" || extension == ".stl" || extension == ".ts";
}

// the meshes of `folder` in name order; two files of the same stem keep their extension
std::vector<Mesh_job> meshes_of(const fs::path& folder)
{
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.is_regular_file() && is_mesh_file(entry.path())) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::map<std::string, int> stems;
  for (const auto& file : files) ++stems[file.stem().string()];
  std::vector<Mesh_job> jobs;
  for (const auto& file : files) {
    const std::string stem = file.stem().string();
    jobs.push_back({stems[stem] > 1 ? file.filename().string() : stem, file});
  }
  return jobs;
}

class Batch
{
public:
  explicit Batch(const Batch_arguments& arguments)
    : arguments_(arguments), output_(arguments.output), records_(output_ / ".gcd-batch")
  {
    make_folders(records_.string());
  }

  int run(bool quiet)
  {
    const std::vector<Mesh_job> all = meshes_of(arguments_.folder);
    std::vector<Mesh_job> pending;
    for (const Mesh_job& job : all) {
      read_record(job);
      if (records_by_mesh_.count(job.name) == 0) recover_record(job);
      if (records_by_mesh_.count(job.name) == 0) pending.push_back(job);
    }
    if (!quiet)
      std::fprintf(stderr, "gcd batch: %zu meshes, %zu finished before, %zu to run, %u jobs\n", all.size(),
                   all.size() - pending.size(), pending.size(), arguments_.jobs);
    Progress_bar::catch_interrupts(false);
    std::map<pid_t, Running_job> running;
    std::size_t next = 0;
    while ((next < pending.size() && !Progress_bar::interrupted()) || !running.empty()) {
      while (next < pending.size() && running.size() < arguments_.jobs && !Progress_bar::interrupted()) {
        const Mesh_job& job = pending[next++];
        running.emplace(start(job), Running_job{job, std::chrono::steady_clock::now()});
        if (!quiet) std::fprintf(stderr, "started %s\n", job.name.c_str());
      }
      wait_for_one(running, quiet);
      write_manifest(all);
    }
    write_manifest(all);
    if (Progress_bar::interrupted()) return exit_interrupted;
    return failures() == 0 ? exit_ok : exit_some_failed;
  }

private:
  fs::path record_path(const Mesh_job& job) const { return records_ / (job.name + ".record.json"); }
  fs::path log_path(const Mesh_job& job) const { return records_ / (job.name + ".log"); }
  std::string prefix(const Mesh_job& job) const { return (output_ / job.name).string(); }

  // the record of a mesh an earlier run finished, if it has one
  void read_record(const Mesh_job& job)
  {
    std::ifstream in(record_path(job));
    if (!in) return;
    json record = json::parse(in, nullptr, false);
    if (!record.is_discarded()) records_by_mesh_[job.name] = std::move(record);
  }

  // a finished mesh whose record the batch did not write before it was killed
  void recover_record(const Mesh_job& job)
  {
    const fs::path document = prefix(job) + ".json";
    if (!fs::exists(document)) return;
    std::ifstream in(document);
    const json decomposition = json::parse(in, nullptr, false);
    if (decomposition.is_discarded()) return;  // not ours: run the mesh again
    write_record(job, {{"mesh", job.name},
                       {"input", job.input.string()},
                       {"status", "ok"},
                       {"exit_code", 0},
                       {"seconds", decomposition["statistics"]["seconds"]["total"]},
                       {"peak_mib", nullptr},
                       {"faces", decomposition["faces"]},
                       {"parts", decomposition["parts"].size()},
                       {"reason", "recorded from its JSON after an interrupted batch"}});
  }

  pid_t start(const Mesh_job& job) const
  {
    std::vector<std::string> arguments = {"gcd", "--quiet", "--json", "decompose", job.input.string(),
                                          "-o", prefix(job)};
    Decomposition_options options = arguments_.options;
    if (options.threads == 0) options.threads = std::max(1u, std::thread::hardware_concurrency() / arguments_.jobs);
    for (const std::string& argument : as_arguments(options)) arguments.push_back(argument);
    std::vector<char*> argv;
    for (std::string& argument : arguments) argv.push_back(argument.data());
    argv.push_back(nullptr);
    const std::string log = log_path(job).string();
    const pid_t pid = fork();
    if (pid < 0) throw Tool_error(exit_internal_error, "fork failed");
    if (pid == 0) {
      // A child whose batch was killed dies with it: started again, the batch runs the mesh
      // again, and no orphan writes the same files meanwhile.
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      const int descriptor = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (descriptor >= 0) {
        dup2(descriptor, STDOUT_FILENO);
        dup2(descriptor, STDERR_FILENO);
      }
      if (arguments_.timeout > 0) alarm(arguments_.timeout);
      execv("/proc/self/exe", argv.data());
      std::_Exit(127);
    }
    return pid;
  }

  void wait_for_one(std::map<pid_t, Running_job>& running, bool quiet)
  {
    int status = 0;
    struct rusage usage {};
    const pid_t pid = wait4(-1, &status, 0, &usage);
    if (pid < 0) {
      // SIGINT or SIGTERM: the children stop through their own callbacks, their meshes
      // left unrecorded for the next run; the loop waits for them
      if (Progress_bar::interrupted())
        for (const auto& child : running) kill(child.first, SIGINT);
      return;
    }
    const auto found = running.find(pid);
    if (found == running.end()) return;
    const Running_job done = found->second;
    running.erase(found);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - done.start).count();
    json record = {{"mesh", done.job.name},
                   {"input", done.job.input.string()},
                   {"seconds", seconds},
                   {"peak_mib", double(usage.ru_maxrss) / 1024.}};
    const bool exited = WIFEXITED(status);
    const int code = exited ? WEXITSTATUS(status) : -1;
    if (exited && code == exit_interrupted) return;  // stopped with the batch: run again next time
    if (!exited && WTERMSIG(status) == SIGINT) return;
    const std::vector<std::string> log = log_lines(done.job);
    const json summary = last_json_line(log);
    if (exited && code == exit_ok && summary.is_object()) {
      record.update({{"status", "ok"}, {"exit_code", 0}, {"faces", summary["faces"]}, {"parts", summary["parts"]},
                     {"reason", ""}});
    } else {
      record.update({{"status", "failed"}, {"exit_code", code}, {"faces", nullptr}, {"parts", nullptr},
                     {"reason", failure_reason(log, status)}});
    }
    write_record(done.job, record);
    if (!quiet)
      std::fprintf(stderr, "%s %s (%.1f s)\n", record["status"].get<std::string>().c_str(), done.job.name.c_str(),
                   seconds);
  }

  // what the child wrote to stdout and stderr
  std::vector<std::string> log_lines(const Mesh_job& job) const
  {
    std::ifstream in(log_path(job));
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }

  // the summary `gcd decompose --json` printed, or null
  static json last_json_line(const std::vector<std::string>& log)
  {
    json last = nullptr;
    for (const std::string& line : log) {
      json parsed = json::parse(line, nullptr, false);
      if (!parsed.is_discarded() && parsed.is_object()) last = parsed;
    }
    return last;
  }

  std::string failure_reason(const std::vector<std::string>& log, int status) const
  {
    if (WIFSIGNALED(status))
      return WTERMSIG(status) == SIGALRM ? "timed out after " + std::to_string(arguments_.timeout) + " s"
                                         : std::string("killed by signal ") + strsignal(WTERMSIG(status));
    std::string reason;
    for (const std::string& line : log)
      if (!line.empty()) reason = line;
    return reason.empty() ? "exit code " + std::to_string(WEXITSTATUS(status)) : reason;
  }

  void write_record(const Mesh_job& job, json record)
  {
    write_file_atomically(record_path(job).string(), record.dump() + "\n");
    records_by_mesh_[job.name] = std::move(record);
  }

  std::size_t failures() const
  {
    std::size_t count = 0;
    for (const auto& entry : records_by_mesh_) count += entry.second["status"] != "ok" ? 1 : 0;
    return count;
  }

  void write_manifest(const std::vector<Mesh_job>& all) const
  {
    std::ostringstream csv;
    csv << "mesh,input,status,exit_code,seconds,peak_mib,faces,parts,reason\n";
    for (const Mesh_job& job : all) {
      const auto found = records_by_mesh_.find(job.name);
      if (found == records_by_mesh_.end()) continue;
      const json& record = found->second;
      const auto field = [&](const char* key) {
        const json& value = record[key];
        if (value.is_null()) return std::string();
        if (value.is_string()) return value.get<std::string>();
        return value.dump();
      };
      std::string reason = field("reason");
      std::replace(reason.begin(), reason.end(), '"', '\'');
      csv << field("mesh") << "," << field("input") << "," << field("status") << "," << field("exit_code") << ","
          << field("seconds") << "," << field("peak_mib") << "," << field("faces") << "," << field("parts") << ",\""
          << reason << "\"\n";
    }
    write_file_atomically((output_ / "manifest.csv").string(), csv.str());
  }

  Batch_arguments arguments_;
  fs::path output_;
  fs::path records_;
  std::map<std::string, json> records_by_mesh_;  // the records of OUT/.gcd-batch, by mesh name
};

}  // namespace

void add_batch_command(CLI::App& app, Common_options& common)
{
  auto arguments = std::make_shared<Batch_arguments>();
  CLI::App* command = app.add_subcommand(
      "batch", "decompose every mesh of a folder (.off, .obj, .ply, .stl, .ts), each in a process of its own; resumable; "
               "OUT/manifest.csv lists what was done, its time and why a mesh failed");
  command->add_option("DIR", arguments->folder, "the folder of meshes")->required()->check(CLI::ExistingDirectory);
  command->add_option("-o,--output", arguments->output, "the folder of the outputs, made if needed")->required();
  command->add_option("-j,--jobs", arguments->jobs, "meshes decomposed at once")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command->add_option("--timeout", arguments->timeout, "seconds allowed per mesh (0: no limit)")->capture_default_str();
  add_decomposition_options(*command, arguments->options);
  command->callback([arguments, &common] {
    const int code = Batch(*arguments).run(common.quiet);
    if (code != exit_ok) throw Tool_error(Exit_code(code), code == exit_interrupted ? "interrupted" : "some meshes failed: see " + arguments->output + "/manifest.csv");
  });
}

}  // namespace gcd_tool
