// Placement and the fit check (see placement.hpp).
#include "core/gcode/placement.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/gcode/number_format.hpp"
#include "core/toolpath/skirt.hpp"

namespace lamina {

namespace {

std::string mm(double v) { return format_number(v, 2); }

}  // namespace

Placement place_on_bed(const Box3& bounds, const PrintSettings& s) {
    if (bounds.empty()) throw InputError("model is empty: nothing to print");
    const Vec3 size = bounds.size();
    const std::string volume = mm(s.bed_x_mm) + " x " + mm(s.bed_y_mm) + " x " + mm(s.max_z_mm) + " mm";
    const std::string model = mm(size.x) + " x " + mm(size.y) + " x " + mm(size.z) + " mm";
    const double h = s.layer_height_mm;
    Placement p;
    p.model_zmin = bounds.min.z;
    // As many layers as slicing planes z = zmin + (i + ½)·h inside the model.
    p.layer_count = static_cast<int>(std::floor(size.z / h + 0.5 + 1e-9));
    if (p.layer_count < 1) {
        // No plane cuts it: nothing but the skirt would be printed. A part a
        // few hundredths of a millimetre tall is usually drawn in other units.
        throw InputError("model is " + format_number(size.z, 4) + " mm tall, less than half a layer (" +
                         mm(h) + " mm): no layer would cut it (model bounds " + model +
                         "; is it drawn in other units?)");
    }
    const double top = p.layer_count * h;
    if (size.x > s.bed_x_mm || size.y > s.bed_y_mm || top > s.max_z_mm + 1e-9) {
        throw InputError("model does not fit printer '" + s.printer_name + "': model bounds " + model +
                         " (printed height " + mm(top) + " mm), build volume " + volume);
    }
    const double margin = toolpath::adhesion_margin_mm(toolpath_settings(s));
    if (size.x + 2 * margin > s.bed_x_mm || size.y + 2 * margin > s.bed_y_mm) {
        throw InputError("model does not fit printer '" + s.printer_name + "' with its skirt/brim: model bounds " +
                         model + " plus " + mm(margin) + " mm on each side, build volume " + volume);
    }
    p.offset_xy = {s.bed_x_mm / 2 - (bounds.min.x + bounds.max.x) / 2,
                   s.bed_y_mm / 2 - (bounds.min.y + bounds.max.y) / 2};
    return p;
}

}  // namespace lamina
