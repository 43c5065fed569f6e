# A program that embeds dermis from its installed package: it makes its own OpenGL
# context (EGL, surfaceless), hands dermis a mesh and a texture it holds in memory,
# renders one frame and copies it into a framebuffer of its own, then writes it.
#   cmake --install build --prefix /tmp/dermis-install
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=/tmp/dermis-install
#   cmake --build build-embed && build-embed/dermis_embed out.png
cmake_minimum_required(VERSION 3.25)
project(dermis_embed LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(dermis 0.1 REQUIRED)

add_executable(dermis_embed main.cpp)
# EGL entry points come through libepoxy, which dermis::core already links.
target_link_libraries(dermis_embed PRIVATE dermis::core)
