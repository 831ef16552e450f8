// The `lamina-nurbs` writer (see model_json.hpp). Numbers are printed with
// std::to_chars in their shortest round-trip form, always with a decimal
// point or exponent so that the reader sees a floating-point number (this
// keeps −0.0 negative), which makes write → parse bit-identical. Layout: one
// face per block, one control-point row per line.
#include <charconv>
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/model/model_json.hpp"

namespace lamina {
namespace {

class JsonText {
  public:
    void raw(std::string_view text) { out_ += text; }
    void string(const std::string& text) {
        try {
            out_ += nlohmann::json(text).dump();
        } catch (const nlohmann::json::type_error&) {
            throw InputError("cannot write the model: the name '" + text + "' is not valid UTF-8");
        }
    }
    void number(double value, const std::string& what) {
        if (!std::isfinite(value))
            throw InputError("cannot write the model: " + what + " is not a finite number");
        char buffer[64];
        const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
        const std::string_view text(buffer, static_cast<std::size_t>(result.ptr - buffer));
        out_ += text;
        if (text.find_first_of(".e") == std::string_view::npos) out_ += ".0";
    }
    void numbers(const std::vector<double>& values, const std::string& what) {
        out_ += '[';
        for (std::size_t i = 0; i < values.size(); ++i) {
            if (i) out_ += ", ";
            number(values[i], what);
        }
        out_ += ']';
    }
    std::string take() { return std::move(out_); }

  private:
    std::string out_;
};

void write_control_net(JsonText& out, const NurbsSurface& s, const std::string& where) {
    out.raw("          \"control_points\": [\n");
    for (int i = 0; i < s.rows; ++i) {
        out.raw("            [");
        for (int j = 0; j < s.cols; ++j) {
            const WeightedPoint& p = s.cp(i, j);
            out.raw(j ? ", [" : "[");
            out.number(p.point.x, where + " control point x");
            out.raw(", ");
            out.number(p.point.y, where + " control point y");
            out.raw(", ");
            out.number(p.point.z, where + " control point z");
            out.raw(", ");
            out.number(p.weight, where + " control point w");
            out.raw("]");
        }
        out.raw(i + 1 < s.rows ? "],\n" : "]\n");
    }
    out.raw("          ]");
}

void write_trim(JsonText& out, const std::vector<TrimLoop>& trim, const std::string& where) {
    out.raw(",\n          \"trim\": [\n");
    for (std::size_t k = 0; k < trim.size(); ++k) {
        out.raw("            [");
        for (std::size_t m = 0; m < trim[k].size(); ++m) {
            out.raw(m ? ", [" : "[");
            out.number(trim[k][m].x, where + " trim u");
            out.raw(", ");
            out.number(trim[k][m].y, where + " trim v");
            out.raw("]");
        }
        out.raw(k + 1 < trim.size() ? "],\n" : "]\n");
    }
    out.raw("          ]");
}

void write_face(JsonText& out, const Face& face, const std::string& where) {
    const NurbsSurface& s = face.surface;
    out.raw("        {\n          \"degree\": [" + std::to_string(s.degree_u) + ", " +
            std::to_string(s.degree_v) + "],\n");
    out.raw(std::string("          \"reversed\": ") + (face.reversed ? "true" : "false") + ",\n");
    out.raw("          \"knots\": [");
    out.numbers(s.knots_u, where + " knots[0]");
    out.raw(", ");
    out.numbers(s.knots_v, where + " knots[1]");
    out.raw("],\n");
    write_control_net(out, s, where);
    if (!face.trim.empty()) write_trim(out, face.trim, where);
    out.raw("\n        }");
}

}  // namespace

std::string write_model_json(const Model& model) {
    JsonText out;
    out.raw("{\n  \"format\": \"lamina-nurbs\",\n  \"version\": 1,\n  \"units\": ");
    out.string(model.units);
    out.raw(",\n  \"bodies\": [\n");
    for (std::size_t b = 0; b < model.bodies.size(); ++b) {
        const Body& body = model.bodies[b];
        out.raw("    {\n      \"name\": ");
        out.string(body.name);
        out.raw(",\n      \"faces\": [\n");
        for (std::size_t f = 0; f < body.faces.size(); ++f) {
            write_face(
                out, body.faces[f],
                "body " + std::to_string(b) + " '" + body.name + "' face " + std::to_string(f));
            out.raw(f + 1 < body.faces.size() ? ",\n" : "\n");
        }
        out.raw(b + 1 < model.bodies.size() ? "      ]\n    },\n" : "      ]\n    }\n");
    }
    out.raw("  ]\n}\n");
    return out.take();
}

}  // namespace lamina
