# The Python module `needlesteer` (pybind11 and numpy from Debian; docs/PYTHON.md), built as
# build/python/needlesteer.cpython-*.so for Debian's /usr/bin/python3, installed into its
# dist-packages (lib/python3/dist-packages: not multiarch, as Debian's python3 looks for it).
set(Python_EXECUTABLE /usr/bin/python3)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG REQUIRED)
# NO_EXTRAS: no link-time optimisation (clang-tidy refuses its -fno-fat-lto-objects), no strip.
pybind11_add_module(needlesteer_python MODULE NO_EXTRAS needlesteer_module.cpp trace_columns.cpp)
set_target_properties(needlesteer_python PROPERTIES OUTPUT_NAME needlesteer)
needlesteer_folder_root(python_root needlesteer_python)
target_include_directories(needlesteer_python PRIVATE ${python_root})
target_link_libraries(needlesteer_python PRIVATE needlesteer_offline spdlog::spdlog)
needlesteer_target_defaults(needlesteer_python)
install(TARGETS needlesteer_python LIBRARY DESTINATION lib/python3/dist-packages
        COMPONENT Runtime)
