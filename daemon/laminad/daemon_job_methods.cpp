// job.* — starting, watching, pausing, resuming and cancelling a print, and
// the sliced layers. Event-loop thread (job.layer may slice on a helper thread).
#include "daemon/laminad/daemon.hpp"

#include "core/error.hpp"
#include "core/slice/layer_json.hpp"
#include "core/slice/layer_slicer.hpp"
#include "core/slice/layer_svg.hpp"
#include "core/gcode/profile.hpp"
#include "daemon/common/log.hpp"
#include "daemon/common/model_loader.hpp"
#include "daemon/common/profile_loader.hpp"
#include "daemon/job/core_job_parts.hpp"
#include "daemon/laminad/job_settings.hpp"

namespace lamina {

using rpc::json;

namespace {
// A job's Done callback as a JSON-RPC answer.
JobManager::Done answer(control::Responder respond, std::function<json()> result) {
    return [respond, result](std::optional<std::string> error) {
        if (error) respond.error(rpc::printer_error, *error);
        else respond.result(result());
    };
}
}  // namespace

json Daemon::job_status() const {
    const JobRecord& r = jobs_.record();
    json status = to_json(r);
    double progress = 0;
    if (r.state == JobState::done) progress = 1;
    else if (r.total_layers > 0 && r.layer_printing > 0)
        progress = static_cast<double>(r.layer_printing) / static_cast<double>(r.total_layers);
    status["progress"] = progress;
    status["elapsed_s"] = jobs_.elapsed_seconds();
    auto remaining = jobs_.remaining_seconds();
    status["remaining_s"] = remaining ? json(*remaining) : json(nullptr);
    status["layers_ahead"] = r.layer_printing >= 0 ? static_cast<long long>(r.layers_sliced) - 1 - r.layer_printing : 0;
    status["loading"] = jobs_.loading();
    status["lookahead_layers"] = jobs_.configured_lookahead();
    status["effective_lookahead_layers"] = jobs_.effective_lookahead();
    status["queued_layers"] = jobs_.queued_layers();
    status["resends"] = printer_.resends();
    return status;
}

json Daemon::start_job(const rpc::Params& p) {
    std::string file = p.string("file");
    std::string path = files_.resolve_existing(file);  // −32005 / −32002
    if (is_running(jobs_.state()))
        throw rpc::RpcError(rpc::wrong_state, refusal_message(jobs_.state(), JobEvent::start));
    std::string profile = p.optional_string("profile").value_or(options_.config.printer.profile);
    std::string material = p.optional_string("material").value_or(options_.config.printer.material);
    auto overrides = p.optional_settings("settings");
    PrintSettings settings;
    double tolerance = 0.02;
    try {
        tolerance = take_tolerance(overrides, tolerance);
        settings = load_print_settings(profile, material, overrides);
        check_settings(settings);
    } catch (const InputError& e) {
        throw rpc::RpcError(rpc::invalid_params, e.what());
    }
    if (std::string error = printer_.begin_job_stream(); !error.empty())
        throw rpc::RpcError(rpc::printer_error, "cannot start the job: " + error);
    JobSpec spec;
    spec.file = file;
    spec.profile = profile;
    // Loading and indexing the model is the worker's first task (a big STEP
    // file takes seconds): a model that cannot be loaded fails the job with
    // the loader's message.
    spec.prepare = [path, settings, tolerance](std::stop_token) {
        Model model = load_model_file(path, nullptr, ModelLoadOptions{tolerance});
        CoreJobParts parts = make_core_job(std::move(model), settings, tolerance);
        return PreparedJob{std::move(parts.source), std::move(parts.planner), parts.index};
    };
    spec.park = ParkSettings{settings.park_x_mm, settings.park_y_mm, settings.park_lift_mm,
                             settings.travel_speed_mm_s * 60, settings.max_feedrate_z_mm_s * 60};
    long long id = 0;
    try {
        id = jobs_.start(std::move(spec));
    } catch (const JobStateError& e) {
        printer_.end_job_stream();
        throw rpc::RpcError(rpc::wrong_state, e.what());
    }
    job_tolerance_mm_ = tolerance;
    return {{"job", id}, {"file", file}, {"profile", profile}, {"state", to_string(jobs_.state())}};
}

void Daemon::slice_layer_for_request(std::size_t index, bool svg, control::Responder respond) {
    std::shared_ptr<const PatchIndex> patches = jobs_.patch_index();
    SliceSettings slicing = patches->settings();
    std::vector<double> heights = layer_heights(patches->bounds(), slicing);
    if (index >= heights.size())
        throw rpc::RpcError(rpc::not_found, "not found: layer " + std::to_string(index) + " (the job has " +
                                                std::to_string(heights.size()) + " layers)");
    double z = heights[index];
    // Slicing takes a while: a helper thread does it and posts the answer.
    answer_from_helper(respond, [this, patches, slicing, z, index, svg] {
        Layer layer = slice_layer(*patches, z, slicing);
        json result = {{"index", index}, {"layer", layer_to_json(layer)}};
        if (svg) {
            SvgOptions options;
            options.tolerance_mm = slicing.tolerance_mm;
            options.title = jobs_.record().file + " layer " + std::to_string(index);
            result["svg"] = layer_to_svg(layer, options);
        }
        return result;
    });
}

void Daemon::register_job_methods() {
    // {"method":"job.start","params":{"file":"sphere.json","profile":"generic-i3","settings":{"infill_density_percent":15}}}
    // → (at once; the model is loaded by the job's worker) {"result":{"job":3,"file":"sphere.json","profile":"generic-i3","state":"slicing"}}
    methods_.add_immediate("job.start", true,
                           [this](const control::CallContext&, const rpc::Params& p) { return start_job(p); });

    // {"method":"job.status"} → {"result":{"state":"printing","layer_printing":12,"layers_sliced":16,
    //   "total_layers":200,"progress":0.06,"lines_sent":5120,"lines_acknowledged":5117,"resends":0,
    //   "elapsed_s":61.2,"remaining_s":950.3,"last_error":"","loading":false,"lookahead_layers":4,
    //   "effective_lookahead_layers":6,"layers_ahead":5,"queued_layers":1}}
    methods_.add_immediate("job.status", false,
                           [this](const control::CallContext&, const rpc::Params&) { return job_status(); });

    // {"method":"job.pause"} → (parked) {"result":{"state":"paused",…}}
    methods_.add("job.pause", control::Method{[this](const control::CallContext&, const rpc::Params&,
                                                     control::Responder respond) {
                                                  try {
                                                      jobs_.pause(answer(respond, [this] { return job_status(); }));
                                                  } catch (const JobStateError& e) {
                                                      throw rpc::RpcError(rpc::wrong_state, e.what());
                                                  }
                                              },
                                              true});

    // {"method":"job.resume"} → (printing again) {"result":{"state":"printing",…}}
    methods_.add("job.resume", control::Method{[this](const control::CallContext&, const rpc::Params&,
                                                      control::Responder respond) {
                                                   try {
                                                       jobs_.resume(answer(respond, [this] { return job_status(); }));
                                                   } catch (const JobStateError& e) {
                                                       throw rpc::RpcError(rpc::wrong_state, e.what());
                                                   }
                                               },
                                               true});

    // {"method":"job.cancel"} → (end script done, heaters off) {"result":{"state":"cancelled",…}}
    methods_.add("job.cancel", control::Method{[this](const control::CallContext&, const rpc::Params&,
                                                      control::Responder respond) {
                                                   try {
                                                       jobs_.cancel("cancelled by a client",
                                                                    answer(respond, [this] { return job_status(); }));
                                                   } catch (const JobStateError& e) {
                                                       throw rpc::RpcError(rpc::wrong_state, e.what());
                                                   }
                                               },
                                               true});

    // {"method":"job.layer","params":{"index":12,"svg":true}} or {"params":{"z":2.5}}
    // → {"result":{"index":12,"layer":{"z":2.5,"regions":[…],"touches":[…]},"svg":"<svg …"}}
    methods_.add("job.layer", control::Method{[this](const control::CallContext&, const rpc::Params& p,
                                                     control::Responder respond) {
                                                  std::shared_ptr<const PatchIndex> job_index = jobs_.patch_index();
                                                  if (!job_index)
                                                      throw rpc::RpcError(rpc::not_found, "not found: no job's model is loaded");
                                                  bool svg = p.optional_boolean("svg").value_or(false);
                                                  std::size_t index = 0;
                                                  if (auto i = p.optional_integer("index", 0, 1000000)) {
                                                      index = static_cast<std::size_t>(*i);
                                                  } else if (auto z = p.optional_number("z")) {
                                                      double h = job_index->settings().layer_height_mm;
                                                      double from = job_index->bounds().min.z;
                                                      if (*z < from) throw rpc::RpcError(rpc::not_found, "not found: z below the model");
                                                      index = static_cast<std::size_t>((*z - from) / h);
                                                  } else {
                                                      throw rpc::RpcError(rpc::invalid_params, "params.index: give index or z");
                                                  }
                                                  slice_layer_for_request(index, svg, respond);
                                              },
                                              false});
}

}  // namespace lamina
