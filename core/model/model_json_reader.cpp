// The strict `lamina-nurbs` reader (see model_json.hpp). The text is parsed
// with nlohmann-json, then walked top-down: model → bodies → faces → fields.
// Every check names where it failed through a Place ("part.json: body 0
// 'sphere' face 2") and the field ("knots[0][3]"), and nothing is defaulted
// except what FORMATS.md defines (a point without w has weight 1; a face
// without `reversed` is not reversed; a face without `trim` is untrimmed).
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/model/model_json.hpp"
#include "core/nurbs/knot_vector.hpp"

namespace lamina {
namespace {

using Json = nlohmann::json;

// The largest degree accepted: far beyond any CAD surface, small enough that
// counts derived from it cannot overflow.
constexpr long long max_degree = 64;

std::string show(double value) {
    std::ostringstream out;
    out.precision(17);
    out << value;
    return out.str();
}

std::string indexed(const std::string& field, std::size_t index) {
    return field + "[" + std::to_string(index) + "]";
}

const char* type_name(const Json& value) {
    if (value.is_number()) return "a number";
    if (value.is_string()) return "a string";
    if (value.is_boolean()) return "a boolean";
    if (value.is_null()) return "null";
    if (value.is_array()) return "an array";
    return "an object";
}

// Where in the model a value sits: the source name plus the body and face, if
// any. fail() adds the field and the detail and throws.
class Place {
  public:
    explicit Place(std::string text) : text_(std::move(text)) {}
    Place body(std::size_t index, const std::string* name) const {
        std::string t = text_ + " body " + std::to_string(index);
        if (name) t += " '" + *name + "'";
        return Place(t);
    }
    Place face(std::size_t index) const { return Place(text_ + " face " + std::to_string(index)); }
    std::string field(const std::string& name) const { return text_ + " " + name; }

    [[noreturn]] void fail(const std::string& field_name, const std::string& detail) const {
        throw InputError(field(field_name) + ": " + detail);
    }

  private:
    std::string text_;
};

const Json& require(const Json& object, const char* key, const Place& place) {
    auto found = object.find(key);
    if (found == object.end()) place.fail(key, "missing (a required field)");
    return *found;
}

void require_object(const Json& value, const Place& place, const std::string& field) {
    if (!value.is_object())
        place.fail(field, std::string("must be an object, not ") + type_name(value));
}

void require_array(const Json& value, const Place& place, const std::string& field) {
    if (!value.is_array())
        place.fail(field, std::string("must be an array, not ") + type_name(value));
}

void refuse_unknown_keys(const Json& object, std::initializer_list<const char*> known,
                         const Place& place, const std::string& what) {
    for (const auto& item : object.items()) {
        bool is_known = false;
        for (const char* k : known) is_known = is_known || item.key() == k;
        if (!is_known) {
            std::string list;
            for (const char* k : known) list += std::string(list.empty() ? "" : ", ") + k;
            place.fail(item.key(), "unknown field in " + what + " (known: " + list + ")");
        }
    }
}

double finite_number(const Json& value, const Place& place, const std::string& field) {
    if (!value.is_number())
        place.fail(field, std::string("must be a number, not ") + type_name(value));
    const double x = value.get<double>();
    if (!std::isfinite(x)) place.fail(field, "is not a finite number");
    return x;
}

long long whole_number(const Json& value, const Place& place, const std::string& field) {
    const double x = finite_number(value, place, field);
    if (x != std::floor(x) || std::fabs(x) > 1e15)
        place.fail(field, show(x) + " is not a whole number");
    return static_cast<long long>(x);
}

std::vector<double> number_list(const Json& value, const Place& place, const std::string& field) {
    require_array(value, place, field);
    std::vector<double> numbers;
    numbers.reserve(value.size());
    for (std::size_t i = 0; i < value.size(); ++i)
        numbers.push_back(finite_number(value[i], place, indexed(field, i)));
    return numbers;
}

// A JSON array of exactly two items, as `degree` and `knots` are.
void require_pair(const Json& value, const Place& place, const std::string& field,
                  const char* meaning) {
    require_array(value, place, field);
    if (value.size() != 2) {
        place.fail(field, "must have 2 entries (" + std::string(meaning) + "), not " +
                              std::to_string(value.size()));
    }
}

WeightedPoint control_point(const Json& value, const Place& place, const std::string& field) {
    require_array(value, place, field);
    if (value.size() != 3 && value.size() != 4)
        place.fail(field, "must be [x, y, z] or [x, y, z, w], not " + std::to_string(value.size()) +
                              " numbers");
    WeightedPoint p;
    p.point = {finite_number(value[0], place, indexed(field, 0) + " (x)"),
               finite_number(value[1], place, indexed(field, 1) + " (y)"),
               finite_number(value[2], place, indexed(field, 2) + " (z)")};
    if (value.size() == 4) {
        p.weight = finite_number(value[3], place, indexed(field, 3) + " (w)");
        if (!(p.weight > 0))
            place.fail(indexed(field, 3) + " (w)", "weight " + show(p.weight) + " must be > 0");
    }
    return p;
}

// Reads control_points into `surface` (rows, cols, points) and checks the
// counts against the knot vectors and degrees already in `surface`.
void read_control_net(const Json& value, const Place& place, NurbsSurface& surface) {
    const std::string field = "control_points";
    require_array(value, place, field);
    if (value.empty()) place.fail(field, "has no rows");
    const std::size_t cols = value[0].is_array() ? value[0].size() : 0;
    for (std::size_t i = 0; i < value.size(); ++i) {
        const std::string row = indexed(field, i);
        require_array(value[i], place, row);
        if (value[i].size() != cols) {
            place.fail(row, "has " + std::to_string(value[i].size()) + " points but row 0 has " +
                                std::to_string(cols) + " (every row needs the same count)");
        }
        for (std::size_t j = 0; j < cols; ++j)
            surface.control_points.push_back(control_point(value[i][j], place, indexed(row, j)));
    }
    const auto expected = [](const std::vector<double>& knots, int degree) {
        return static_cast<long long>(knots.size()) - degree - 1;
    };
    const long long rows_needed = expected(surface.knots_u, surface.degree_u);
    const long long cols_needed = expected(surface.knots_v, surface.degree_v);
    if (static_cast<long long>(value.size()) != rows_needed) {
        place.fail(field, "has " + std::to_string(value.size()) + " rows, but knots[0] (" +
                              std::to_string(surface.knots_u.size()) + " knots) with degree[0] " +
                              std::to_string(surface.degree_u) + " needs " +
                              std::to_string(rows_needed) + " (rows = knots − degree − 1)");
    }
    if (static_cast<long long>(cols) != cols_needed) {
        place.fail(field, "has " + std::to_string(cols) + " columns, but knots[1] (" +
                              std::to_string(surface.knots_v.size()) + " knots) with degree[1] " +
                              std::to_string(surface.degree_v) + " needs " +
                              std::to_string(cols_needed) + " (columns = knots − degree − 1)");
    }
    surface.rows = static_cast<int>(value.size());
    surface.cols = static_cast<int>(cols);
}

TrimLoop trim_loop(const Json& value, const Place& place, const std::string& field) {
    require_array(value, place, field);
    if (value.size() < 3)
        place.fail(field,
                   "has " + std::to_string(value.size()) + " points; a loop needs at least 3");
    TrimLoop loop;
    for (std::size_t k = 0; k < value.size(); ++k) {
        const std::string point = indexed(field, k);
        require_array(value[k], place, point);
        if (value[k].size() != 2)
            place.fail(point,
                       "must be [u, v], not " + std::to_string(value[k].size()) + " numbers");
        loop.push_back({finite_number(value[k][0], place, indexed(point, 0) + " (u)"),
                        finite_number(value[k][1], place, indexed(point, 1) + " (v)")});
    }
    if (loop.front() == loop.back())
        place.fail(
            field,
            "its last point repeats the first (loops close implicitly; give each point once)");
    return loop;
}

Face read_face(const Json& value, const Place& place, double scale) {
    refuse_unknown_keys(value, {"degree", "knots", "control_points", "trim", "reversed"}, place,
                        "a face");
    Face face;
    NurbsSurface& s = face.surface;

    const Json& degree = require(value, "degree", place);
    require_pair(degree, place, "degree", "u and v");
    for (std::size_t k = 0; k < 2; ++k) {
        const long long d = whole_number(degree[k], place, indexed("degree", k));
        if (d < 1 || d > max_degree)
            place.fail(indexed("degree", k),
                       std::to_string(d) + " must be between 1 and " + std::to_string(max_degree));
        (k == 0 ? s.degree_u : s.degree_v) = static_cast<int>(d);
    }

    const Json& knots = require(value, "knots", place);
    require_pair(knots, place, "knots", "u and v");
    s.knots_u = number_list(knots[0], place, "knots[0]");
    s.knots_v = number_list(knots[1], place, "knots[1]");
    for (std::size_t k = 0; k < 2; ++k) {
        const int d = k == 0 ? s.degree_u : s.degree_v;
        const std::size_t count = (k == 0 ? s.knots_u : s.knots_v).size();
        if (count < static_cast<std::size_t>(2 * (d + 1))) {
            place.fail(indexed("knots", k), "has " + std::to_string(count) +
                                                " knots, too few for degree " + std::to_string(d) +
                                                " (a clamped vector needs at least " +
                                                std::to_string(2 * (d + 1)) + ")");
        }
    }

    read_control_net(require(value, "control_points", place), place, s);
    validate_knot_vector(s.knots_u, s.degree_u, s.rows, place.field("knots[0]"));
    validate_knot_vector(s.knots_v, s.degree_v, s.cols, place.field("knots[1]"));
    if (scale != 1) {
        for (WeightedPoint& p : s.control_points) p.point = p.point * scale;
    }

    if (auto reversed = value.find("reversed"); reversed != value.end()) {
        if (!reversed->is_boolean())
            place.fail("reversed",
                       std::string("must be true or false, not ") + type_name(*reversed));
        face.reversed = reversed->get<bool>();
    }
    if (auto trim = value.find("trim"); trim != value.end()) {
        require_array(*trim, place, "trim");
        if (trim->empty()) place.fail("trim", "is empty (leave it out for an untrimmed face)");
        for (std::size_t k = 0; k < trim->size(); ++k)
            face.trim.push_back(trim_loop((*trim)[k], place, indexed("trim", k)));
    }
    return face;
}

Body read_body(const Json& value, std::size_t index, const Place& model_place, double scale) {
    const std::string field = indexed("bodies", index);
    require_object(value, model_place, field);
    const Place unnamed = model_place.body(index, nullptr);
    const Json& name = require(value, "name", unnamed);
    if (!name.is_string())
        unnamed.fail("name", std::string("must be a string, not ") + type_name(name));
    Body body;
    body.name = name.get<std::string>();
    const Place place = model_place.body(index, &body.name);
    refuse_unknown_keys(value, {"name", "faces"}, place, "a body");

    const Json& faces = require(value, "faces", place);
    require_array(faces, place, "faces");
    if (faces.empty()) place.fail("faces", "is empty (a body is a closed solid and needs faces)");
    for (std::size_t k = 0; k < faces.size(); ++k) {
        const Place face_place = place.face(k);
        require_object(faces[k], place, indexed("faces", k));
        body.faces.push_back(read_face(faces[k], face_place, scale));
    }
    return body;
}

// "line 3, column 14: " for the first occurrence of `literal`, or "".
std::string position_of(std::string_view text, const std::string& literal) {
    const auto at = literal.empty() ? std::string_view::npos : text.find(literal);
    if (at == std::string_view::npos) return "";
    std::size_t line = 1, line_start = 0;
    for (std::size_t k = 0; k < at; ++k) {
        if (text[k] == '\n') {
            ++line;
            line_start = k + 1;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(at - line_start + 1) +
           ": ";
}

Json parse_text(std::string_view text, const std::string& source_name) {
    if (text.find_first_not_of(" \t\r\n") == std::string_view::npos)
        throw InputError(source_name + ": the file is empty");
    // nlohmann keeps the last of two equal keys; a file that says a field twice
    // is ambiguous, so it is refused instead.
    std::vector<std::vector<std::string>> keys_of_open_objects;
    const auto refuse_duplicate_keys = [&](int, Json::parse_event_t event, Json& parsed) {
        if (event == Json::parse_event_t::object_start) keys_of_open_objects.emplace_back();
        if (event == Json::parse_event_t::object_end) keys_of_open_objects.pop_back();
        if (event == Json::parse_event_t::key) {
            std::vector<std::string>& keys = keys_of_open_objects.back();
            const std::string key = parsed.get<std::string>();
            if (std::find(keys.begin(), keys.end(), key) != keys.end())
                throw InputError(source_name + ": the field '" + key +
                                 "' appears twice in one object");
            keys.push_back(key);
        }
        return true;
    };
    try {
        return Json::parse(text, refuse_duplicate_keys);
    } catch (const Json::parse_error& e) {
        std::string detail = e.what();
        if (auto bracket = detail.find("] ");
            detail.rfind("[json.exception", 0) == 0 && bracket != std::string::npos)
            detail = detail.substr(bracket + 2);
        const bool at_end = e.byte >= text.size();
        throw InputError(source_name + ": not valid JSON" +
                         (at_end ? " (the file is truncated)" : "") + ": " + detail + " (byte " +
                         std::to_string(e.byte) + ")");
    } catch (const Json::out_of_range& e) {
        // A literal beyond the range of a double ("1e999"): nlohmann names the
        // literal but not where it is, so find it to give line and column.
        const std::string detail = e.what();
        const auto open = detail.find('\'');
        const auto close = detail.rfind('\'');
        const std::string literal = open < close ? detail.substr(open + 1, close - open - 1) : "";
        throw InputError(source_name + ": " + position_of(text, literal) + "the number " + literal +
                         " is beyond the range of a double (not a finite number)");
    }
}

}  // namespace

double millimetres_per_unit(std::string_view units) {
    if (units == "mm") return 1;
    if (units == "cm") return 10;
    if (units == "m") return 1000;
    if (units == "in") return 25.4;
    return 0;
}

Model parse_model_json(std::string_view text, const std::string& source_name) {
    const Json root = parse_text(text, source_name);
    const Place place(source_name + ":");
    if (!root.is_object())
        throw InputError(source_name + ": must be a JSON object, not " + type_name(root));
    refuse_unknown_keys(root, {"format", "version", "units", "bodies"}, place, "the model");

    const Json& format = require(root, "format", place);
    if (!format.is_string() || format.get<std::string>() != "lamina-nurbs")
        place.fail("format", format.dump() + " is not \"lamina-nurbs\"");
    const long long version = whole_number(require(root, "version", place), place, "version");
    if (version != 1)
        place.fail("version",
                   std::to_string(version) + " is not supported (this reader reads version 1)");
    const Json& units = require(root, "units", place);
    if (!units.is_string())
        place.fail("units", std::string("must be a string, not ") + type_name(units));
    const double scale = millimetres_per_unit(units.get<std::string>());
    if (scale == 0)
        place.fail("units", units.dump() + " is not one of \"mm\", \"cm\", \"m\", \"in\"");

    const Json& bodies = require(root, "bodies", place);
    require_array(bodies, place, "bodies");
    if (bodies.empty()) place.fail("bodies", "is empty (the model has nothing to print)");
    Model model;
    model.units = "mm";
    for (std::size_t i = 0; i < bodies.size(); ++i)
        model.bodies.push_back(read_body(bodies[i], i, place, scale));
    return model;
}

}  // namespace lamina
