/* A test-only stand-in for Windows' bcryptprimitives.dll, for wine builds that lack it
 * (Debian's wine 8 does): the Rust standard library's Windows build imports ProcessPrng from
 * it to seed its hash maps, so without it the FMU's DLL does not load at all.
 *
 * The test builds it with x86_64-w64-mingw32-gcc -shared beside the host executable, where
 * the loader looks first; it never goes into an archive, whose DLLs must run on real Windows
 * with the system's own bcryptprimitives.dll.
 *
 * ProcessPrng is documented to always succeed and the standard library does not look at
 * its result, so a failure here must not pass silently with unfilled bytes: it ends the
 * process instead. */
#define WIN32_LEAN_AND_MEAN
#include <windows.h>
#include <ntsecapi.h> /* RtlGenRandom, exported by advapi32 as SystemFunction036 */
#include <stdio.h>
#include <stdlib.h>

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    /* RtlGenRandom takes a ULONG length, 32 bits on Win64, where SIZE_T is 64 */
    while (length > 0) {
        ULONG chunk = length > 0x7FFFFFFFu ? 0x7FFFFFFFu : (ULONG)length;
        if (!RtlGenRandom(data, chunk)) {
            fputs("bcryptprimitives stand-in: RtlGenRandom failed\n", stderr);
            abort();
        }
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
