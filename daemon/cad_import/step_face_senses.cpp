// Looking up a face's STEP entity and its same_sense (see step_face_senses.hpp).
#include "daemon/cad_import/step_face_senses.hpp"

#include <StepShape_FaceSurface.hxx>
#include <XSControl_TransferReader.hxx>
#include <XSControl_WorkSession.hxx>

namespace lamina::cad {

std::optional<bool> step_same_sense(const XSControl_Reader& reader, const TopoDS_Face& face) {
    Handle(XSControl_WorkSession) session = reader.WS();
    if (session.IsNull()) return std::nullopt;
    Handle(XSControl_TransferReader) transfer = session->TransferReader();
    if (transfer.IsNull()) return std::nullopt;
    for (int mode : {1, 3}) {
        Handle(Standard_Transient) entity = transfer->EntityFromShapeResult(face, mode);
        Handle(StepShape_FaceSurface) step_face = Handle(StepShape_FaceSurface)::DownCast(entity);
        if (!step_face.IsNull()) return step_face->SameSense();
    }
    return std::nullopt;
}

}  // namespace lamina::cad
