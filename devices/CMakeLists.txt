# Tracker devices. Layer rule: graph/ (value types, clocks), take/, QtCore,
# QtSerialPort, libusb and Eigen only; never QtGui or QtWidgets.
#
# kg_polhemus: the protocols as pure code (parsers, command builders, the session's
# state machine, frame conversion): no I/O, no threads; the fuzz targets and the
# emulator link it alone.
add_library(kg_polhemus STATIC
  polhemus/polhemus_record.h polhemus/polhemus_record.cpp
  polhemus/wire_values.h
  polhemus/fastrak_protocol.h polhemus/fastrak_protocol.cpp
  polhemus/liberty_protocol.h polhemus/liberty_protocol.cpp
  polhemus/polhemus_frame.h polhemus/polhemus_frame.cpp
  polhemus/polhemus_session.h polhemus/polhemus_session.cpp
  polhemus/fastrak_device_model.h polhemus/fastrak_device_model.cpp
)
target_link_libraries(kg_polhemus PUBLIC kg_graph PRIVATE kg_warnings)

# kg_devices: transports (serial through QtSerialPort, USB through libusb-1.0), the
# device thread, the lock-free feed to the graph, the hub that shares a device between
# nodes, and enumeration.
find_package(Qt6 REQUIRED COMPONENTS SerialPort)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
add_library(kg_devices STATIC
  byte_transport.h
  serial_transport.h serial_transport.cpp
  usb_transport.h usb_transport.cpp
  tracker_feed.h
  device_uri.h device_uri.cpp
  tracker_device.h tracker_device.cpp
  device_hub.h device_hub.cpp
  live_tracker.h live_tracker.cpp
  polhemus_tracker.h polhemus_tracker.cpp
  device_list.h device_list.cpp
)
target_link_libraries(kg_devices PUBLIC kg_polhemus kg_graph Qt6::Core PRIVATE kg_io Qt6::SerialPort PkgConfig::LIBUSB kg_warnings)
