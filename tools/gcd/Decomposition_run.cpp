#include "Decomposition_run.h"

#include "Default_mesh_reading.h"
#include "Exit_codes.h"

#include <CGAL/Generalized_cylinder_decomposition/Exact_cover_solver.h>
#include <CGAL/Generalized_cylinder_decomposition/Greedy_set_cover_solver.h>
#include <CGAL/Generalized_cylinder_decomposition/Invalid_input.h>
#include <CGAL/Generalized_cylinder_decomposition/Named_parameters.h>
#include <CGAL/Generalized_cylinder_decomposition/No_cover_found.h>

#include <chrono>
#include <functional>
#include <memory>
#include <type_traits>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

namespace gcd_tool {

namespace GCD = CGAL::Generalized_cylinder_decomposition;

static_assert(std::is_same_v<Mesh, Default_decomposition::Mesh> && std::is_same_v<Kernel, Default_decomposition::Kernel>,
              "the tool runs the pipeline compiled in gcd_default_decomposition");

Mesh read_mesh(const std::string& path, GCD::Mesh_repair_report& repairs)
{
  Mesh mesh;
  if (!GCD::read_and_repair_mesh(path, mesh, repairs)) throw Tool_error(exit_bad_input, path + ": " + repairs.error);
  return mesh;
}

namespace {

// The free function's sequence of stages, run here one by one so that the progress bar
// can name the stage it is in.
template <class ConcurrencyTag>
bool run_stages(Decomposed_mesh& result, const Decomposition_options& options, Progress_bar& progress)
{
  const auto start = std::chrono::steady_clock::now();
  const std::function<bool(double)> callback = [&progress](double fraction) { return progress(fraction); };
  typename Default_decomposition::Decomposition<ConcurrencyTag> decomposition(
      result.mesh, CGAL::parameters::cylindricity_threshold(options.cylindricity_threshold)
                       .description_length(options.description_length)
                       .profile_weight(options.profile_weight)
                       .tolerance(options.tolerance)
                       .number_of_samples(options.samples)
                       .random_seed(options.seed)
                       .joint_pricing(options.joint_pricing)
                       .joint_measurement(options.joint_measurement)
                       .joint_parts(options.joint_parts)
                       .inner_and_outer_walls(options.inner_and_outer_walls)
                       .step_splitting(options.step_splitting)
                       .waist_splitting(options.waist_splitting)
                       .boundary_refinement(options.boundary_refinement)
                       .callback(callback));
  const auto stage = [&progress](const char* name, const auto& work) {
    progress.set_stage(name);
    return work();
  };
  if (!stage("sampling", [&] { return decomposition.sample(); }) ||
      !stage("local cylinders", [&] { return decomposition.build_local_cylinders(); }) ||
      !stage("merging", [&] { return decomposition.merge(); }) ||
      !stage("blocks and joints", [&] { return decomposition.build_blocks_and_joints(); }) ||
      !stage("candidates", [&] { return decomposition.build_candidates(); }))
    return false;
  progress.set_stage("cover");
  const GCD::Set_cover cover = options.overlapping_cover ? decomposition.solve(GCD::Greedy_set_cover_solver())
                                                         : decomposition.solve(GCD::Exact_cover_solver());
  if (decomposition.cancelled()) return false;
  std::vector<std::size_t> face_part;
  result.parts = decomposition.parts(cover, face_part);
  progress.set_stage("boundaries");
  if (!options.overlapping_cover && !decomposition.refine_boundaries(result.parts, face_part)) return false;
  result.face_part.assign(num_faces(result.mesh), 0);
  const auto& face_list = decomposition.face_list();
  for (std::size_t i = 0; i < face_list.size(); ++i) result.face_part[face_list[i].idx()] = face_part[i];
  result.statistics = decomposition.statistics();
  result.statistics.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.set_stage("done");
  decomposition.finish();
  return true;
}

}  // namespace

Decomposed_mesh decompose_file(const std::string& input, const Decomposition_options& options, Progress_bar& progress)
{
  Decomposed_mesh result;
  result.input = input;
  progress.set_stage("reading");
  result.mesh = read_mesh(input, result.repairs);
  bool finished = false;
  try {
#ifdef CGAL_LINKED_WITH_TBB
    std::unique_ptr<tbb::global_control> thread_limit;
    if (options.threads > 1)
      thread_limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                           options.threads);
#endif
    finished = options.threads == 1 ? run_stages<CGAL::Sequential_tag>(result, options, progress)
                                    : run_stages<CGAL::Parallel_if_available_tag>(result, options, progress);
  } catch (const GCD::Invalid_input& error) {
    throw Tool_error(exit_bad_input, input + ": " + error.what());
  } catch (const GCD::No_cover_found& error) {
    throw Tool_error(exit_internal_error, input + ": " + error.what());
  }
  progress.finish();
  if (!finished) throw Tool_error(exit_interrupted, input + ": interrupted");
  return result;
}

}  // namespace gcd_tool
