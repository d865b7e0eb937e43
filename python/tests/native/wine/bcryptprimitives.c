/* A stand-in for Windows' bcryptprimitives.dll, for the win64 test under wine ONLY.
 *
 * Rust's std (1.78 and later) imports ProcessPrng from bcryptprimitives.dll, which every
 * Windows 10 and 11 has but wine 8.0 (Debian 12) does not, so without this the FMU's DLL does
 * not load under wine. python/tests/native/test_win64.py builds this file with mingw into the test's
 * temporary directory, beside the test host's .exe, where the Windows loader looks first. It is
 * never built by fmu-build and never shipped in a .fmu: on Windows the system's DLL is used.
 *
 * ProcessPrng(data, len) fills data with len random bytes and always returns TRUE; here it is
 * forwarded to RtlGenRandom (advapi32's SystemFunction036), which takes a ULONG length. */
#include <windows.h>
#include <ntsecapi.h>

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T len) {
    while (len > 0) {
        ULONG n = len > 0x40000000 ? 0x40000000 : (ULONG)len;
        if (!RtlGenRandom(data, n)) return FALSE;
        data += n;
        len -= n;
    }
    return TRUE;
}
