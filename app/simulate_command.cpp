// The simulate subcommand (see the header).
#include "app/simulate_command.hpp"

#include <optional>
#include <sstream>
#include <system_error>

#include "app/exit_codes.hpp"
#include "fem/core/check.hpp"
#include "fem/io/atomic_file.hpp"
#include "fem/io/mesh_reader.hpp"
#include "fem/io/provenance.hpp"
#include "fem/io/restart_reader.hpp"
#include "fem/io/result_writer.hpp"
#include "fem/io/scenario_reader.hpp"
#include "fem/solver/simulation.hpp"
#include "fem/valve/valve_scenario.hpp"

namespace valveplan::app {
namespace {

/// Creates `directory` (and missing parents); returns the topmost folder created, empty
/// when it existed. Throws OutputError when it cannot, or when the path is not a folder.
std::filesystem::path create_output_directory(const std::filesystem::path& directory) {
  std::error_code error;
  if (std::filesystem::exists(directory, error)) {
    if (!std::filesystem::is_directory(directory, error))
      throw fem::OutputError("output path " + directory.string() + " exists and is not a folder");
    return {};
  }
  std::filesystem::path topmost = std::filesystem::absolute(directory, error);
  while (topmost.has_parent_path() && topmost.parent_path() != topmost &&
         !std::filesystem::exists(topmost.parent_path(), error))
    topmost = topmost.parent_path();
  if (!std::filesystem::create_directories(directory, error) && error)
    throw fem::OutputError("cannot create output folder " + directory.string() + ": " +
                           error.message());
  return topmost;
}

/// Removes folders this run created, if still empty (bad input found after creation).
void remove_created(const std::filesystem::path& directory, const std::filesystem::path& topmost) {
  if (topmost.empty()) return;
  std::error_code error;
  std::filesystem::path current = std::filesystem::absolute(directory, error);
  while (true) {
    if (!std::filesystem::remove(current, error)) return;  // not empty or gone: stop
    if (current == topmost || !current.has_parent_path()) return;
    current = current.parent_path();
  }
}

nlohmann::json error_fields(const std::exception& error) {
  if (const auto* input = dynamic_cast<const fem::InputError*>(&error))
    return {{"kind", "input"}, {"file", input->file()}, {"line", input->line()}};
  if (const auto* config = dynamic_cast<const fem::ConfigError*>(&error))
    return {{"kind", "config"}, {"key", config->key()}};
  return {{"kind", "other"}};
}

int shell_quads(const fem::Mesh& mesh) {
  int quads = 0;
  for (const fem::ShellElement& shell : mesh.shells) quads += shell.is_quad() ? 1 : 0;
  return quads;
}

int run(const SimulateOptions& options, Log& log, std::filesystem::path* created) {
  std::error_code error;
  if (std::filesystem::exists(options.output, error) &&
      !std::filesystem::is_directory(options.output, error))
    throw fem::InputError(options.output.string(), 0, "output path exists and is not a folder");
  const std::string text = fem::read_scenario_text(options.scenario);
  fem::Scenario scenario = fem::parse_scenario(text, options.scenario);
  log.detail("read scenario " + options.scenario.string(),
             {{"scenario", options.scenario.string()}});
  fem::Mesh mesh;
  if (scenario.valve) {
    fem::ValveModel valve = fem::load_valve(scenario);
    scenario = fem::complete_valve_scenario(std::move(scenario), valve);
    mesh = std::move(valve.mesh);
  } else {
    mesh = fem::read_mesh_source(scenario.mesh).mesh;
  }
  const std::string mesh_name = scenario.valve ? scenario.valve->source : scenario.mesh.string();
  const int quads = shell_quads(mesh);
  log.detail("read mesh " + mesh_name + ": " + std::to_string(mesh.node_count()) +
                 " nodes, " + std::to_string(quads) + " quads, " +
                 std::to_string(mesh.shells.size() - quads) + " triangles, " +
                 std::to_string(mesh.springs.size()) + " springs",
             {{"mesh", mesh_name}, {"nodes", mesh.node_count()}});
  fem::validate_scenario(scenario, mesh);
  std::optional<fem::SimulationStart> start;
  std::vector<fem::InputFile> extra_inputs;
  if (!options.start.empty()) {
    const std::filesystem::path file = fem::restart_file_of(options.start);
    start = fem::read_restart(file, mesh.node_count());
    extra_inputs.push_back(fem::hashed_input_file("start", file));
    log.detail("warm start from " + file.string() + " at t = " + std::to_string(start->time),
               {{"start", file.string()}, {"time", start->time}});
  }

  *created = create_output_directory(options.output);
  fem::SimulationHooks hooks;
  hooks.progress = [&log](double fraction, const std::string& message) {
    log.progress(fraction, message);
  };
  hooks.on_attempt = [&log](const fem::IncrementRecord& attempt) {
    std::ostringstream line;
    if (attempt.support_share)
      line << "support move to " << *attempt.support_share << " of the start's (share "
           << attempt.increment << "): ";
    else
      line << "increment to t = " << attempt.time << " (dt " << attempt.increment << "): ";
    line << (attempt.accepted ? "converged" : "cut back") << ", " << attempt.iterations
         << " Newton iterations";
    if (attempt.rounds > 0) line << " in " << attempt.rounds << " pseudo-transient steps";
    if (!attempt.accepted) line << " (" << attempt.newton.message << ")";
    log.detail(line.str(), {{"time", attempt.time}, {"accepted", attempt.accepted}});
  };
  const fem::SimulationResult result =
      fem::simulate(scenario, mesh, hooks, start ? &*start : nullptr);
  log.end_progress();
  for (const fem::StepReport& step : result.steps)
    log.detail("step " + step.name + ": " + (step.converged ? "converged" : "failed") + ", " +
                   std::to_string(step.increments) + " increments (" +
                   std::to_string(step.failed_increments) + " cut back), " +
                   std::to_string(step.newton_iterations) + " Newton iterations" +
                   (step.message.empty() ? "" : ": " + step.message),
               {{"step", step.name}, {"converged", step.converged}});
  fem::write_results(options.output, scenario, text, mesh, result, extra_inputs);

  std::ostringstream summary;
  summary.precision(3);
  summary << (result.converged ? "converged" : "failed to converge") << ": " << result.steps.size()
          << " step(s), " << result.newton_iterations << " Newton iterations, " << std::fixed
          << result.wall_seconds << " s; results in " << options.output.string();
  const nlohmann::json fields = {{"status", result.converged ? "converged" : "failed"},
                                 {"output", options.output.string()}};
  if (result.converged) {
    log.info(summary.str(), fields);
    return exit_success;
  }
  log.error(summary.str() + (result.message.empty() ? "" : " (" + result.message + ")"), fields);
  return exit_not_converged;
}

}  // namespace

int run_simulate(const SimulateOptions& options) {
  Log log(options.log_mode, stderr);
  std::filesystem::path created;
  try {
    return run(options, log, &created);
  } catch (const fem::InputError& error) {
    remove_created(options.output, created);
    log.error(error.what(), error_fields(error));
    return exit_bad_input;
  } catch (const fem::ConfigError& error) {
    remove_created(options.output, created);
    log.error(error.what(), error_fields(error));
    return exit_bad_input;
  } catch (const fem::OutputError& error) {
    log.error(error.what(), {{"kind", "output"}});
    return exit_output_error;
  } catch (const std::exception& error) {
    log.error(std::string("internal error: ") + error.what(), {{"kind", "internal"}});
    return exit_internal_error;
  }
}

}  // namespace valveplan::app
