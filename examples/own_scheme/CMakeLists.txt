# A scheme of one's own, registered by name and run under formsim's faults: built against
# the installed package,
#   cmake --install build --prefix ~/.local
#   cmake -S examples/own_scheme -B build-own -DCMAKE_PREFIX_PATH=~/.local && cmake --build build-own
#   build-own/formsim_own_scheme ~/.local/share/formsim/scenarios/faults/leader_loss_two_leaders.toml
# tests/install builds and runs it the same way.
cmake_minimum_required(VERSION 3.25)
project(formsim_own_scheme LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(formsim 0.1 REQUIRED)

add_executable(formsim_own_scheme main.cpp plain_consensus.cpp)
target_link_libraries(formsim_own_scheme PRIVATE formsim::scenarios)
