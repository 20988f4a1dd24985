# nxtmap_transport: moves bytes (TCP, serial, Bluetooth RFCOMM, socket pairs) behind
# common/byte_stream.h. The only code in the project that includes Boost.Asio; its public
# headers do not, and it does not depend on nxtmap_protocol.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BLUEZ REQUIRED IMPORTED_TARGET bluez)

add_library(nxtmap_transport
  asio_stream.cpp
  bluetooth_address.cpp
  descriptor_stream.cpp
  endpoint_uri.cpp
  open.cpp
  rfcomm_stream.cpp
  serial_stream.cpp
  socket_pair.cpp
  tcp_listener.cpp
  tcp_stream.cpp
)
target_link_libraries(nxtmap_transport
  PUBLIC nxtmap_common
  PRIVATE Boost::system Threads::Threads)
# Only BlueZ's headers (sockaddr_rc, BTPROTO_RFCOMM) are used; nothing from libbluetooth.
target_include_directories(nxtmap_transport PRIVATE ${BLUEZ_INCLUDE_DIRS})

if(BUILD_TESTING)
  nxtmap_add_test(NAME transport_test
    SOURCES endpoint_uri_test.cpp bluetooth_address_test.cpp stream_conformance_test.cpp
            tcp_stream_test.cpp serial_stream_test.cpp rfcomm_stream_test.cpp open_test.cpp
    LIBS nxtmap_transport PkgConfig::BLUEZ util
    TIMEOUT 60)
endif()
