/* A minimal FMI 2.0 Co-Simulation host: load the FMU's shared library (LoadLibrary on
 * Windows, dlopen elsewhere), instantiate it, set up the experiment, initialize, do one
 * step, read one Real output, free the instance and print the value (%.17g).
 * Used by fmu/tests/win64.rs: built with `zig cc -target x86_64-windows-gnu` and run
 * under wine on binaries/win64/<id>.dll, and built natively on binaries/linux64/<id>.so.
 *
 * usage: fmi_host LIBRARY GUID OUTPUT_VR STEP [INPUT_VR INPUT_VALUE]
 * Only the C standard library and the OS loader; the types are FMI 2.0's (fmi2TypesPlatform.h). */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#ifdef _WIN32
#include <windows.h>
typedef HMODULE lib_t;
static lib_t lib_open(const char *p) { return LoadLibraryA(p); }
static void *lib_sym(lib_t l, const char *n) { return (void *)GetProcAddress(l, n); }
static void lib_close(lib_t l) { FreeLibrary(l); }
#else
#include <dlfcn.h>
typedef void *lib_t;
static lib_t lib_open(const char *p) { return dlopen(p, RTLD_NOW | RTLD_LOCAL); }
static void *lib_sym(lib_t l, const char *n) { return dlsym(l, n); }
static void lib_close(lib_t l) { dlclose(l); }
#endif

typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Boolean;
typedef const char *fmi2String;
typedef int fmi2Status; /* fmi2OK = 0 */
typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
typedef struct {
    fmi2CallbackLogger logger;
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(fmi2ComponentEnvironment, fmi2Status);
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status st, fmi2String cat, fmi2String msg, ...) {
    (void)env;
    fprintf(stderr, "[%s %d %s] %s\n", name ? name : "?", st, cat ? cat : "?", msg ? msg : "");
}

#define SYM(T, name)                                                  \
    T name = (T)lib_sym(lib, #name);                                  \
    if (!name) {                                                      \
        fprintf(stderr, "fmi_host: %s not exported\n", #name);        \
        return 3;                                                     \
    }
#define CHECK(call)                                                   \
    if ((st = (call)) != 0) {                                         \
        fprintf(stderr, "fmi_host: %s returned %d\n", #call, st);     \
        return 4;                                                     \
    }

typedef fmi2Component (*Instantiate)(fmi2String, int, fmi2String, fmi2String, const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
typedef fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
typedef fmi2Status (*OneArg)(fmi2Component);
typedef fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
typedef fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
typedef fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Real *);
typedef void (*FreeInstance)(fmi2Component);

int main(int argc, char **argv) {
    if (argc != 5 && argc != 7) {
        fprintf(stderr, "usage: fmi_host LIBRARY GUID OUTPUT_VR STEP [INPUT_VR INPUT_VALUE]\n");
        return 2;
    }
    lib_t lib = lib_open(argv[1]);
    if (!lib) {
        fprintf(stderr, "fmi_host: cannot load %s\n", argv[1]);
        return 3;
    }
    SYM(Instantiate, fmi2Instantiate)
    SYM(SetupExperiment, fmi2SetupExperiment)
    SYM(OneArg, fmi2EnterInitializationMode)
    SYM(OneArg, fmi2ExitInitializationMode)
    SYM(SetReal, fmi2SetReal)
    SYM(DoStep, fmi2DoStep)
    SYM(GetReal, fmi2GetReal)
    SYM(OneArg, fmi2Terminate)
    SYM(FreeInstance, fmi2FreeInstance)
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    fmi2Component c = fmi2Instantiate("host", 1 /* fmi2CoSimulation */, argv[2], NULL, &cb, 0, 0);
    if (!c) {
        fprintf(stderr, "fmi_host: fmi2Instantiate returned NULL\n");
        return 4;
    }
    fmi2Status st;
    fmi2ValueReference out = (fmi2ValueReference)strtoul(argv[3], NULL, 10);
    double h = strtod(argv[4], NULL), y = 0.0;
    CHECK(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0))
    CHECK(fmi2EnterInitializationMode(c))
    CHECK(fmi2ExitInitializationMode(c))
    if (argc == 7) {
        fmi2ValueReference in = (fmi2ValueReference)strtoul(argv[5], NULL, 10);
        double u = strtod(argv[6], NULL);
        CHECK(fmi2SetReal(c, &in, 1, &u))
    }
    CHECK(fmi2DoStep(c, 0.0, h, 1))
    CHECK(fmi2GetReal(c, &out, 1, &y))
    CHECK(fmi2Terminate(c))
    fmi2FreeInstance(c);
    lib_close(lib);
    printf("%.17g\n", y);
    return 0;
}
