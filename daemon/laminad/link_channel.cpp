// See link_channel.hpp.
#include "daemon/laminad/link_channel.hpp"

#include <asio/post.hpp>

#include "daemon/common/log.hpp"

namespace lamina {

void LinkChannel::open(link::PrinterLink& printer_link) {
    link_ = &printer_link;
    // With the debug log on, every line each way is logged ("wire" component).
    if (log_level() == LogLevel::debug) {
        printer_link.set_traffic_trace([](const std::string& line) { log_debug("wire", line); });
    }
    buffer_.clear();
    acknowledged_ = 0;
    finished_ = false;
}

void LinkChannel::close() {
    link_ = nullptr;
    buffer_.clear();
    finished_ = true;
}

void LinkChannel::finish() {
    finished_ = true;
    wake_link();
}

bool LinkChannel::ready() const {
    if (link_)
        log_debug("channel", std::string("ready? finished ") + (finished_ ? "yes" : "no") + ", connection " +
                                 link::to_string(link_->connection_state()) + ", stream " +
                                 link::to_string(link_->stream_state()));
    return link_ != nullptr && !finished_ && link_->connection_state() == link::ConnectionState::ready &&
           link_->stream_state() != link::StreamState::failed;
}

void LinkChannel::send(std::string line) {
    if (!link_) return;
    buffer_.push_back(std::move(line));
    wake_link();
}

void LinkChannel::emergency_stop() {
    if (link_) link_->emergency_stop();
}

void LinkChannel::wake_link() {
    if (wake_posted_ || !link_) return;
    wake_posted_ = true;
    asio::post(io_, [this] {
        wake_posted_ = false;
        if (link_) link_->lines_available();
    });
}

std::optional<std::string> LinkChannel::next() {
    if (buffer_.empty()) return std::nullopt;
    std::string line = std::move(buffer_.front());
    buffer_.pop_front();
    asio::post(io_, [this] {
        if (listener_.room) listener_.room();
    });
    return line;
}

void LinkChannel::on_link_acknowledged(long long job_lines_acknowledged) {
    long long fresh = job_lines_acknowledged - acknowledged_;
    if (fresh <= 0) return;
    acknowledged_ = job_lines_acknowledged;
    asio::post(io_, [this, fresh] {
        for (long long i = 0; i < fresh; ++i)
            if (listener_.acknowledged) listener_.acknowledged();
    });
}

}  // namespace lamina
