// The job's line path into the PrinterLink: the job manager pushes lines
// (PrinterChannel), the link pulls them (link::LineSource) as its window
// allows. It holds at most one line beyond what the link has taken, so a
// pause stops the flow within one line. Acknowledgements come back from the
// link's callback (cumulative) and are handed to the job manager one by one,
// posted so the link's engine is never re-entered from its own callback.
// Event-loop thread only.
#pragma once

#include <deque>
#include <functional>
#include <string>

#include <asio/io_context.hpp>

#include "daemon/job/printer_channel.hpp"
#include "drivers/link/delivery_engine.hpp"
#include "drivers/link/printer_link.hpp"

namespace lamina {

class LinkChannel : public PrinterChannel, public link::LineSource {
public:
    struct Listener {
        std::function<void()> acknowledged;  // one line acknowledged
        std::function<void()> room;          // the link took a line: room for more
    };

    LinkChannel(asio::io_context& io, Listener listener) : io_(io), listener_(std::move(listener)) {}

    // A stream over `link` begins (lines from now on go to it) / has ended.
    void open(link::PrinterLink& link);
    void close();
    // The job has nothing more to send: the link drains and ends the stream.
    void finish();
    bool is_open() const { return link_ != nullptr; }

    // The link's cumulative count of job lines acknowledged in this stream.
    void on_link_acknowledged(long long job_lines_acknowledged);

    // PrinterChannel
    bool ready() const override;
    std::size_t room() const override { return buffer_.empty() && !finished_ ? 1 : 0; }
    void send(std::string line) override;
    void emergency_stop() override;

    // link::LineSource
    std::optional<std::string> next() override;
    bool exhausted() const override { return finished_ && buffer_.empty(); }

private:
    void wake_link();

    asio::io_context& io_;
    Listener listener_;
    link::PrinterLink* link_ = nullptr;
    std::deque<std::string> buffer_;
    long long acknowledged_ = 0;
    bool finished_ = false;
    bool wake_posted_ = false;
};

}  // namespace lamina
