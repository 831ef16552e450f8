// files.* and model.inspect — the models folder. Event-loop thread (model.inspect
// loads and counts on a helper thread).
#include "daemon/laminad/daemon.hpp"

#include "core/error.hpp"
#include "core/slice/patch_index.hpp"
#include "daemon/common/model_loader.hpp"

namespace lamina {

using rpc::json;

void Daemon::inspect_model_for_request(const std::string& path, double tolerance, control::Responder respond) {
    answer_from_helper(respond, [path, tolerance] {
        std::vector<std::string> warnings;
        Model model = load_model_file(path, &warnings, ModelLoadOptions{tolerance});
        SliceSettings settings;
        settings.tolerance_mm = tolerance;
        PatchIndex index = PatchIndex::build(model, settings);
        json bodies = json::array();
        for (const Body& b : model.bodies) bodies.push_back({{"name", b.name}, {"faces", b.faces.size()}});
        const Box3 box = index.bounds();
        const std::size_t tiny = index.tiny_patch_count(PatchIndex::count_limit_for_reports);
        return json{{"bodies", bodies},
                    {"bounds", {{"min", {box.min.x, box.min.y, box.min.z}}, {"max", {box.max.x, box.max.y, box.max.z}}}},
                    {"bezier_patches", index.bezier_patch_count()},
                    {"tiny_patches", tiny},
                    {"tiny_patches_counted_all", tiny < PatchIndex::count_limit_for_reports},
                    {"warnings", warnings}};
    });
}

void Daemon::register_file_methods() {
    // {"method":"files.list"} → {"result":{"files":[{"name":"sphere.json","size":5120,"modified":1765650000.1}]}}
    methods_.add_immediate("files.list", false, [this](const control::CallContext&, const rpc::Params&) {
        return json{{"files", files_.list()}, {"folder", files_.folder()}};
    });

    // {"method":"files.upload","params":{"name":"part.json","offset":0,"data":"eyJmb3Jt…","final":true}}
    // → {"result":{"name":"part.json","stored":5120,"final":true}}
    methods_.add_immediate("files.upload", true, [this](const control::CallContext&, const rpc::Params& p) {
        return files_.upload(p.string("name"), p.integer("offset", 0, 1LL << 40), p.string("data"),
                             p.optional_boolean("final").value_or(false));
    });

    // {"method":"files.delete","params":{"name":"part.json"}} → {"result":{"deleted":"part.json"}}
    methods_.add_immediate("files.delete", true, [this](const control::CallContext&, const rpc::Params& p) {
        std::string name = p.string("name");
        files_.remove(name);
        return json{{"deleted", name}};
    });

    // {"method":"model.inspect","params":{"file":"sphere.json"}}
    // → {"result":{"bodies":[{"name":"sphere","faces":1}],"bounds":{"min":[…],"max":[…]},
    //     "bezier_patches":8,"tiny_patches":2048,"tiny_patches_counted_all":true,"warnings":[]}}
    // Loading a STEP file and counting its tiny patches take seconds: a helper
    // thread does it and posts the answer, so a print in progress is never held
    // up (the event loop feeds the printer).
    methods_.add("model.inspect", control::Method{[this](const control::CallContext&, const rpc::Params& p,
                                                         control::Responder respond) {
                                                      std::string path = files_.resolve_existing(p.string("file"));
                                                      double tolerance =
                                                          p.optional_number("tolerance").value_or(job_tolerance_mm_);
                                                      inspect_model_for_request(path, tolerance, respond);
                                                  },
                                                  false});
}

}  // namespace lamina
