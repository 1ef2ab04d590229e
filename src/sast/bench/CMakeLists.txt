#SPDX - License - Identifier : BSD - 3 - Clause
target_sources(sast PRIVATE benchmark.cpp)
