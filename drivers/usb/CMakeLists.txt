# USB discovery: libserialport port listing, libusb devices and hot-plug,
# port↔device matching and the known-board table.
lamina_add_library(lamina_drivers_usb DEPS PkgConfig::LIBUSB PkgConfig::LIBSERIALPORT lamina_drivers_transport lamina_asio)
