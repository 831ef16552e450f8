// Marlin's EMERGENCY_PARSER: watches every received byte as it arrives (in
// the serial interrupt, before the receive buffer), so M112 acts at once even
// when the buffer and the command ring are full. Recognises "M112" (and
// "N<n> M112*<cs>") at the start of a line, acting at its end. Pure code.
#pragma once

#include <string>

namespace lamina {

class EmergencyParser {
  public:
    // Feeds one received byte; true when it completed an M112 line.
    bool feed(char c);

  private:
    std::string line_;  // bounded: only the start of a line matters
};

}  // namespace lamina
