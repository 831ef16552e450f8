# Byte transports: termios + Asio over a tty or pty (serial_port, fd_transport),
# pty pairs for the mock printer, and the drivers' log sink.
lamina_add_library(lamina_drivers_transport DEPS lamina_asio)
