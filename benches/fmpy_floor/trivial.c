/* A trivial FMI 3 Co-Simulation FMU for the fmpy floor benchmark (python -m quadfmu.cli.floor).
 * It keeps whatever is set and returns it; its doStep computes nothing. The benchmark packs it
 * in place of one of our FMUs' binaries (same modelDescription.xml, same value references), so
 * the same fmpy master loop over it measures what fmpy and the master cost with no model at
 * all. Only the functions that loop calls are here. Never shipped. */
#include <stdlib.h>

#include "fmi3Functions.h"

#define SLOTS 4096

typedef struct {
    fmi3Float64 reals[SLOTS];
    fmi3Int32 integers[SLOTS];
    fmi3Boolean booleans[SLOTS];
} Trivial;

static int known(const fmi3ValueReference vr[], size_t n) {
    for (size_t i = 0; i < n; i++) {
        if (vr[i] >= SLOTS) return 0;
    }
    return 1;
}

const char *fmi3GetVersion(void) { return fmi3Version; }

fmi3Status fmi3SetDebugLogging(fmi3Instance instance, fmi3Boolean on, size_t n, const fmi3String categories[]) {
    (void)instance; (void)on; (void)n; (void)categories;
    return fmi3OK;
}

fmi3Instance fmi3InstantiateCoSimulation(fmi3String name, fmi3String token, fmi3String resources,
                                         fmi3Boolean visible, fmi3Boolean loggingOn, fmi3Boolean eventModeUsed,
                                         fmi3Boolean earlyReturnAllowed, const fmi3ValueReference required[],
                                         size_t nRequired, fmi3InstanceEnvironment environment,
                                         fmi3LogMessageCallback log, fmi3IntermediateUpdateCallback update) {
    (void)name; (void)token; (void)resources; (void)visible; (void)loggingOn; (void)eventModeUsed;
    (void)earlyReturnAllowed; (void)required; (void)nRequired; (void)environment; (void)log; (void)update;
    return calloc(1, sizeof(Trivial));
}

void fmi3FreeInstance(fmi3Instance instance) { free(instance); }

fmi3Status fmi3EnterInitializationMode(fmi3Instance instance, fmi3Boolean toleranceDefined, fmi3Float64 tolerance,
                                       fmi3Float64 startTime, fmi3Boolean stopTimeDefined, fmi3Float64 stopTime) {
    (void)instance; (void)toleranceDefined; (void)tolerance; (void)startTime; (void)stopTimeDefined; (void)stopTime;
    return fmi3OK;
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance instance) { (void)instance; return fmi3OK; }

fmi3Status fmi3Terminate(fmi3Instance instance) { (void)instance; return fmi3OK; }

#define ACCESSORS(Type, CType, field)                                                                        \
    fmi3Status fmi3Get##Type(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, CType values[], \
                             size_t n) {                                                                     \
        Trivial *t = instance;                                                                               \
        if (!t || nvr != n || !known(vr, nvr)) return fmi3Error;                                             \
        for (size_t i = 0; i < nvr; i++) values[i] = t->field[vr[i]];                                        \
        return fmi3OK;                                                                                       \
    }                                                                                                        \
    fmi3Status fmi3Set##Type(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,                \
                             const CType values[], size_t n) {                                               \
        Trivial *t = instance;                                                                               \
        if (!t || nvr != n || !known(vr, nvr)) return fmi3Error;                                             \
        for (size_t i = 0; i < nvr; i++) t->field[vr[i]] = values[i];                                        \
        return fmi3OK;                                                                                       \
    }

ACCESSORS(Float64, fmi3Float64, reals)
ACCESSORS(Int32, fmi3Int32, integers)
ACCESSORS(Boolean, fmi3Boolean, booleans)

fmi3Status fmi3SetString(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                         const fmi3String values[], size_t n) {
    (void)values;
    return instance && nvr == n && known(vr, nvr) ? fmi3OK : fmi3Error;
}

fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 currentCommunicationPoint,
                      fmi3Float64 communicationStepSize, fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                      fmi3Boolean *eventHandlingNeeded, fmi3Boolean *terminateSimulation, fmi3Boolean *earlyReturn,
                      fmi3Float64 *lastSuccessfulTime) {
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!instance) return fmi3Error;
    *eventHandlingNeeded = fmi3False;
    *terminateSimulation = fmi3False;
    *earlyReturn = fmi3False;
    *lastSuccessfulTime = currentCommunicationPoint + communicationStepSize;
    return fmi3OK;
}
