// Opening a serial port: any baud rate, exclusive access, DTR policies that
// tolerate a pty, and clear errors naming the path.
#include "drivers/transport/serial_port.hpp"

#include <gtest/gtest.h>

#include <asio/io_context.hpp>

#include "drivers/transport/driver_log.hpp"
#include "drivers/transport/pty_pair.hpp"

namespace lamina {
namespace {

std::string error_of(asio::io_context& io, const SerialOptions& options) {
    try {
        open_serial_port(io, options);
    } catch (const TransportError& e) {
        return e.what();
    }
    return "";
}

TEST(SerialPort, Opens250000BaudAndDescribesItself) {
    asio::io_context io;
    PtyPair pair = open_pty_pair();
    auto port = open_serial_port(io, {pair.slave_path, 250000, DtrPolicy::keep});
    EXPECT_TRUE(port->is_open());
    EXPECT_EQ(port->describe(), pair.slave_path + " at 250000 baud");
}

TEST(SerialPort, ASecondOpenerIsRefusedWhileTheFirstHoldsThePort) {
    asio::io_context io;
    PtyPair pair = open_pty_pair();
    auto first = open_serial_port(io, {pair.slave_path, 115200, DtrPolicy::keep});
    const std::string error = error_of(io, {pair.slave_path, 115200, DtrPolicy::keep});
    EXPECT_NE(error.find(pair.slave_path), std::string::npos) << error;
    EXPECT_NE(error.find("in use"), std::string::npos) << error;
    first.reset();
    EXPECT_NO_THROW(open_serial_port(io, {pair.slave_path, 115200, DtrPolicy::keep}));
}

TEST(SerialPort, DtrPoliciesAreIgnoredWithANoteOnAPty) {
    asio::io_context io;
    PtyPair pair = open_pty_pair();
    std::vector<std::string> notes;
    DriverLogSink previous =
        set_driver_log_sink([&](const std::string& line) { notes.push_back(line); });
    EXPECT_NO_THROW(open_serial_port(io, {pair.slave_path, 115200, DtrPolicy::assert_high}));
    set_driver_log_sink(previous);
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("DTR policy ignored"), std::string::npos);
}

TEST(SerialPort, MissingDeviceIsAnErrorNamingThePath) {
    asio::io_context io;
    const std::string error = error_of(io, {"/dev/ttyLAMINA_NONE", 115200, DtrPolicy::keep});
    EXPECT_EQ(error, "/dev/ttyLAMINA_NONE: cannot open: No such file or directory");
}

TEST(SerialPort, ANonTerminalIsRefused) {
    asio::io_context io;
    EXPECT_EQ(error_of(io, {"/dev/null", 115200, DtrPolicy::keep}),
              "/dev/null: not a terminal device");
}

TEST(SerialPort, ZeroBaudIsRefused) {
    asio::io_context io;
    PtyPair pair = open_pty_pair();
    EXPECT_NE(
        error_of(io, {pair.slave_path, 0, DtrPolicy::keep}).find("baud rate must be positive"),
        std::string::npos);
}

TEST(DtrPolicy, ParsesItsThreeNames) {
    EXPECT_EQ(parse_dtr_policy("keep"), DtrPolicy::keep);
    EXPECT_EQ(parse_dtr_policy("assert"), DtrPolicy::assert_high);
    EXPECT_EQ(parse_dtr_policy("pulse"), DtrPolicy::pulse_reset);
    EXPECT_THROW(parse_dtr_policy("toggle"), TransportError);
}

}  // namespace
}  // namespace lamina
