# drivers/link: the printer line protocol. The pure part (framing, reply
# classifier, line reader, history, flow window, deadlines, capabilities, the
# two state machines and the delivery engine) does no I/O and is table-tested;
# printer_link.cpp drives it over a Transport on the io_context thread.
lamina_add_library(lamina_drivers_link DEPS lamina_asio lamina_core_base)
