# app: the programs. ballcloth-cli (headless model and runs), ballcloth-sim (the bench on
# pseudo-terminals) and, with BALLCLOTH_BUILD_GUI, the operator GUI ballcloth; app/common holds the
# options they share.
add_subdirectory(common)
add_subdirectory(cli)
add_subdirectory(sim)
if(BALLCLOTH_BUILD_GUI)
  add_subdirectory(gui)
endif()
