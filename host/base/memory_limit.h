#pragma once
// The memory one command may ask for on behalf of its input. Every allocation sized by an input
// (samples, grid nodes) is estimated first and refused past this limit, so a typo in --samples
// or a field file that claims 2^28 nodes exits 2 with the bytes it needs instead of dying in
// std::bad_alloc or swapping the machine to a halt.
#include <cstdint>
#include <string>

namespace eglider {

// Half of the physical memory (sysconf), unless set_memory_limit_bytes was called (--max-memory).
std::uint64_t memory_limit_bytes();
void set_memory_limit_bytes(std::uint64_t bytes);

// "--max-memory" text: a whole number of bytes with an optional K, M, G or T suffix (powers of
// 1024), e.g. 512M. InputError naming the option otherwise.
std::uint64_t parse_memory_size(const std::string& option, const std::string& text);

// InputError "WHAT needs N bytes (X GiB), more than the memory limit of L bytes (Y GiB; raise it
// with --max-memory)" when `bytes` exceeds memory_limit_bytes().
void require_memory(const std::string& what, double bytes);

// The peak resident memory of this process so far (VmHWM of /proc/self/status), 0 where the
// system does not say.
std::uint64_t peak_resident_bytes();

}  // namespace eglider
