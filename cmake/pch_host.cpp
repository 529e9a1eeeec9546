// Compiled by the precompiled-header host targets of cmake/precompiled_headers.cmake: an empty
// translation unit whose only job is to give CMake a target to build the shared .gch files in.
