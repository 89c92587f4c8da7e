#pragma once
// Start-up on a machine where a page fault is dear: glibc's malloc asked for huge pages.
//
// Building the default track's scene touches about 280 MB: the city's meshes, their chunked copy
// for the renderer, and the driver's copy of that in its buffers. With 4 KB pages that was 70,500
// page faults in `redline play --frames 3` on this project's machine, a virtual machine where a
// fault costs several microseconds: `perf record` put a quarter of the start-up in the fault
// handler. glibc (2.35 on) can back malloc's large blocks with transparent huge pages, but only
// from a tunable read at process start (GLIBC_TUNABLES=glibc.malloc.hugetlb=1). So `play` and
// `render` run themselves again, once, with it set: 12,900 faults. `play --frames 3`, four
// alternating runs, start counted from main()'s first line in the first process: the first frame
// at 0.81 to 0.94 s against 1.09 to 1.28 s with the tunable set off. The re-execution costs the
// dynamic loader's work a second time, tens of milliseconds (with the tunable set before start,
// 0.53 to 0.74 s).
//
// Nothing is done where the kernel offers no transparent huge pages, where GLIBC_TUNABLES already
// names the tunable (the user's choice, or this having run: no loop), under AddressSanitizer
// (its allocator is not glibc's) or valgrind (which would not follow), or where execv fails (the
// run goes on as it was).

#include <optional>
#include <string>

namespace redline {

/// GLIBC_TUNABLES with malloc's huge pages added to `current` (null when unset); empty when
/// `current` names glibc.malloc.hugetlb already.
std::optional<std::string> tunablesWithHugePages(const char* current);

/// Whether the kernel's transparent_hugepage/enabled text (as in /sys/kernel/mm) lets a
/// process have them: "[always]" or "[madvise]" selected.
bool transparentHugePagesOffered(const std::string& enabled_text);

/// Whether this process's malloc was asked for huge pages (GLIBC_TUNABLES names hugetlb=1 or 2).
bool mallocHugePages();

/// Runs this program again with malloc's huge pages asked for, where that applies (above);
/// returns only where it does not.
void reexecWithHugePages(char** argv);

}  // namespace redline
