/* Test-only stand-in for Windows' bcryptprimitives.dll, for wine versions without it (Debian
 * 12's wine 8.0): Rust's standard library (>= 1.78) imports ProcessPrng from it on Windows 10+,
 * where the system DLL is always there. fmu/tests/win64.rs builds it with zig next to the host
 * only when wine has no bcryptprimitives.dll of its own; it is never shipped in an .fmu.
 * ProcessPrng here forwards to RtlGenRandom (advapi32's SystemFunction036). */
#include <windows.h>
BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);
__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T len) {
    while (len > 0) {
        ULONG n = len > 0x10000000 ? 0x10000000 : (ULONG)len;
        if (!SystemFunction036(data, n)) return FALSE;
        data += n;
        len -= n;
    }
    return TRUE;
}
