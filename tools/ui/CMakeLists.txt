# tools/ui: the HTTP + WebSocket server behind `rlbridge ui` and `rlbridge core --ui` (API.md),
# with the page of assets/ compiled in.
file(GLOB rlbridge_ui_assets CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/assets/*)
set(rlbridge_ui_embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_assets_data.cc)
add_custom_command(
  OUTPUT ${rlbridge_ui_embedded}
  COMMAND ${CMAKE_COMMAND} -DASSETS_DIR=${CMAKE_CURRENT_SOURCE_DIR}/assets -DOUTPUT=${rlbridge_ui_embedded}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${rlbridge_ui_assets} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "Embedding tools/ui/assets/ into rlbridge ui"
  VERBATIM)

add_library(rlbridge_ui STATIC
  access_token.cc
  components_json.cc
  embedded_assets.cc
  ${rlbridge_ui_embedded}
  experiment_api.cc
  experiment_manager.cc
  frame_renderer.cc
  session_feed.cc
  ui_server.cc
)
# Programs that link rlbridge_ui also link rlbridge_presenters themselves (an OBJECT library's
# registrations reach only the targets that link it directly).
target_link_libraries(rlbridge_ui PUBLIC rlbridge_core rlbridge_reporting rlbridge_plot rlbridge_sweep rlbridge_net nlohmann_json::nlohmann_json
                                         PkgConfig::Cairo
                                         Boost::system spdlog::spdlog Threads::Threads)
