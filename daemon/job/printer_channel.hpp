// What the job manager needs from the printer side, as a small interface: the
// real one wraps the PrinterLink (daemon/laminad/link_channel.hpp), tests use a
// fake that acknowledges on command. Event-loop thread only. The channel calls
// JobManager::on_line_acknowledged() once per acknowledged line, in order.
#pragma once

#include <cstddef>
#include <string>

namespace lamina {

class PrinterChannel {
public:
    virtual ~PrinterChannel() = default;
    // Connected and past the handshake: lines can be sent.
    virtual bool ready() const = 0;
    // How many more lines it takes now. Kept small (the link's window plus
    // about one line) so that pausing stops the flow within one line.
    virtual std::size_t room() const = 0;
    virtual void send(std::string line) = 0;
    // M112 at once, ahead of everything queued (the link adds heaters off).
    virtual void emergency_stop() = 0;
};

}  // namespace lamina
