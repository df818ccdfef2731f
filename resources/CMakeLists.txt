# The bundled sample session: the simulator's output for a fixed seed, made at build time
# (22 strokes like the thesis' protocol). It is what the README's main command opens.
set(PUTTKIN_SAMPLE_SESSION_DIR ${PROJECT_BINARY_DIR}/sample-session CACHE INTERNAL "")
add_custom_command(
  OUTPUT ${PUTTKIN_SAMPLE_SESSION_DIR}/session.json
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${PUTTKIN_SAMPLE_SESSION_DIR}
  COMMAND puttkin-cli simulate --trials 22 --seed 2026 --name "Puttkin sample session (simulated)"
          --out ${PUTTKIN_SAMPLE_SESSION_DIR} > ${PROJECT_BINARY_DIR}/sample-session.log 2>&1
  DEPENDS puttkin-cli ${CMAKE_CURRENT_SOURCE_DIR}/models/blade_putter.json
  COMMENT "Simulating the bundled sample session (22 strokes)"
  VERBATIM)
add_custom_target(sample_session ALL DEPENDS ${PUTTKIN_SAMPLE_SESSION_DIR}/session.json)

install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/puttkin/models
        COMPONENT application)
install(DIRECTORY ${PUTTKIN_SAMPLE_SESSION_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/puttkin/samples/session
        COMPONENT application)
