/*
 * The FMI 3.0 functions that a plain co-simulation FMU of this project does not support
 * (Model Exchange, Scheduled Execution, clocks, event mode, configuration mode,
 * derivatives, dependencies, and whatever the including file did not define): each one
 * returns fmi3Error (an instantiation function: NULL).
 *
 * An FMU defines FMI3_HAS_<name> (e.g. FMI3_HAS_GetFloat64) for every function it
 * implements itself, then includes this file after fmi3Functions.h. The signatures are
 * those of fmpy's fmi3FunctionTypes.h; fmpy loads every FMI 3.0 function of a binary, so
 * all of them must exist.
 */
#ifndef AUV_FMI_FMI3_UNSUPPORTED_H
#define AUV_FMI_FMI3_UNSUPPORTED_H

#ifndef FMI3_HAS_SetDebugLogging
fmi3Status fmi3SetDebugLogging(fmi3Instance instance, fmi3Boolean loggingOn, size_t nCategories, const fmi3String categories[])
{ (void)instance; (void)loggingOn; (void)nCategories; (void)categories; return fmi3Error; }
#endif

#ifndef FMI3_HAS_InstantiateModelExchange
fmi3Instance fmi3InstantiateModelExchange(fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn, fmi3InstanceEnvironment instanceEnvironment, fmi3LogMessageCallback logMessage)
{ (void)instanceName; (void)instantiationToken; (void)resourcePath; (void)visible; (void)loggingOn; (void)instanceEnvironment; (void)logMessage; return NULL; }
#endif

#ifndef FMI3_HAS_InstantiateCoSimulation
fmi3Instance fmi3InstantiateCoSimulation(fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn, fmi3Boolean eventModeUsed, fmi3Boolean earlyReturnAllowed, const fmi3ValueReference requiredIntermediateVariables[], size_t nRequiredIntermediateVariables, fmi3InstanceEnvironment instanceEnvironment, fmi3LogMessageCallback logMessage, fmi3IntermediateUpdateCallback intermediateUpdate)
{ (void)instanceName; (void)instantiationToken; (void)resourcePath; (void)visible; (void)loggingOn; (void)eventModeUsed; (void)earlyReturnAllowed; (void)requiredIntermediateVariables; (void)nRequiredIntermediateVariables; (void)instanceEnvironment; (void)logMessage; (void)intermediateUpdate; return NULL; }
#endif

#ifndef FMI3_HAS_InstantiateScheduledExecution
fmi3Instance fmi3InstantiateScheduledExecution(fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn, fmi3InstanceEnvironment instanceEnvironment, fmi3LogMessageCallback logMessage, fmi3ClockUpdateCallback clockUpdate, fmi3LockPreemptionCallback lockPreemption, fmi3UnlockPreemptionCallback unlockPreemption)
{ (void)instanceName; (void)instantiationToken; (void)resourcePath; (void)visible; (void)loggingOn; (void)instanceEnvironment; (void)logMessage; (void)clockUpdate; (void)lockPreemption; (void)unlockPreemption; return NULL; }
#endif

#ifndef FMI3_HAS_FreeInstance
void fmi3FreeInstance(fmi3Instance instance)
{ (void)instance;  }
#endif

#ifndef FMI3_HAS_EnterInitializationMode
fmi3Status fmi3EnterInitializationMode(fmi3Instance instance, fmi3Boolean toleranceDefined, fmi3Float64 tolerance, fmi3Float64 startTime, fmi3Boolean stopTimeDefined, fmi3Float64 stopTime)
{ (void)instance; (void)toleranceDefined; (void)tolerance; (void)startTime; (void)stopTimeDefined; (void)stopTime; return fmi3Error; }
#endif

#ifndef FMI3_HAS_ExitInitializationMode
fmi3Status fmi3ExitInitializationMode(fmi3Instance instance)
{ (void)instance; return fmi3Error; }
#endif

#ifndef FMI3_HAS_EnterEventMode
fmi3Status fmi3EnterEventMode(fmi3Instance instance)
{ (void)instance; return fmi3Error; }
#endif

#ifndef FMI3_HAS_Terminate
fmi3Status fmi3Terminate(fmi3Instance instance)
{ (void)instance; return fmi3Error; }
#endif

#ifndef FMI3_HAS_Reset
fmi3Status fmi3Reset(fmi3Instance instance)
{ (void)instance; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetFloat32
fmi3Status fmi3GetFloat32(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, fmi3Float32 values[], size_t nValues)
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)values; (void)nValues; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetFloat64
fmi3Status fmi3GetFloat64(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, fmi3Float64 values[], size_t nValues)
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)values; (void)nValues; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetInt8
fmi3Status fmi3GetInt8(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, fmi3Int8 values[], size_t nValues)
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)values; (void)nValues; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetUInt8
fmi3Status fmi3GetUInt8(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, fmi3UInt8 values[], size_t nValues)
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)values; (void)nValues; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetInt16
fmi3Status fmi3GetInt16(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, fmi3Int16 values[], size_t nValues)
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)values; (void)nValues; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetUInt16
fmi3Status fmi3GetUInt16(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, fmi3UInt16 values[], size_t nValues)
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)values; (void)nValues; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetInt32
fmi3Status fmi3GetInt32(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, fmi3Int32 values[], size_t nValues)
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)values; (void)nValues; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetUInt32
fmi3Status fmi3GetUInt32(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, fmi3UInt32 values[], size_t nValues)
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)values; (void)nValues; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetInt64
fmi3Status fmi3GetInt64(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, fmi3Int64 values[], size_t nValues)
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)values; (void)nValues; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetUInt64
fmi3Status fmi3GetUInt64(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, fmi3UInt64 values[], size_t nValues)
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)values; (void)nValues; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetBoolean
fmi3Status fmi3GetBoolean(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, fmi3Boolean values[], size_t nValues)
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)values; (void)nValues; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetString
fmi3Status fmi3GetString(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, fmi3String values[], size_t nValues)
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)values; (void)nValues; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetBinary
fmi3Status fmi3GetBinary(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, size_t valueSizes[], fmi3Binary values[], size_t nValues)
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)valueSizes; (void)values; (void)nValues; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetClock
fmi3Status fmi3GetClock(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, fmi3Clock values[])
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)values; return fmi3Error; }
#endif

#ifndef FMI3_HAS_SetFloat32
fmi3Status fmi3SetFloat32(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, const fmi3Float32 values[], size_t nValues)
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)values; (void)nValues; return fmi3Error; }
#endif

#ifndef FMI3_HAS_SetFloat64
fmi3Status fmi3SetFloat64(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, const fmi3Float64 values[], size_t nValues)
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)values; (void)nValues; return fmi3Error; }
#endif

#ifndef FMI3_HAS_SetInt8
fmi3Status fmi3SetInt8(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, const fmi3Int8 values[], size_t nValues)
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)values; (void)nValues; return fmi3Error; }
#endif

#ifndef FMI3_HAS_SetUInt8
fmi3Status fmi3SetUInt8(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, const fmi3UInt8 values[], size_t nValues)
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)values; (void)nValues; return fmi3Error; }
#endif

#ifndef FMI3_HAS_SetInt16
fmi3Status fmi3SetInt16(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, const fmi3Int16 values[], size_t nValues)
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)values; (void)nValues; return fmi3Error; }
#endif

#ifndef FMI3_HAS_SetUInt16
fmi3Status fmi3SetUInt16(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, const fmi3UInt16 values[], size_t nValues)
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)values; (void)nValues; return fmi3Error; }
#endif

#ifndef FMI3_HAS_SetInt32
fmi3Status fmi3SetInt32(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, const fmi3Int32 values[], size_t nValues)
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)values; (void)nValues; return fmi3Error; }
#endif

#ifndef FMI3_HAS_SetUInt32
fmi3Status fmi3SetUInt32(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, const fmi3UInt32 values[], size_t nValues)
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)values; (void)nValues; return fmi3Error; }
#endif

#ifndef FMI3_HAS_SetInt64
fmi3Status fmi3SetInt64(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, const fmi3Int64 values[], size_t nValues)
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)values; (void)nValues; return fmi3Error; }
#endif

#ifndef FMI3_HAS_SetUInt64
fmi3Status fmi3SetUInt64(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, const fmi3UInt64 values[], size_t nValues)
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)values; (void)nValues; return fmi3Error; }
#endif

#ifndef FMI3_HAS_SetBoolean
fmi3Status fmi3SetBoolean(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, const fmi3Boolean values[], size_t nValues)
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)values; (void)nValues; return fmi3Error; }
#endif

#ifndef FMI3_HAS_SetString
fmi3Status fmi3SetString(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, const fmi3String values[], size_t nValues)
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)values; (void)nValues; return fmi3Error; }
#endif

#ifndef FMI3_HAS_SetBinary
fmi3Status fmi3SetBinary(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, const size_t valueSizes[], const fmi3Binary values[], size_t nValues)
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)valueSizes; (void)values; (void)nValues; return fmi3Error; }
#endif

#ifndef FMI3_HAS_SetClock
fmi3Status fmi3SetClock(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, const fmi3Clock values[])
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)values; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetNumberOfVariableDependencies
fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance instance, fmi3ValueReference valueReference, size_t* nDependencies)
{ (void)instance; (void)valueReference; (void)nDependencies; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetVariableDependencies
fmi3Status fmi3GetVariableDependencies(fmi3Instance instance, fmi3ValueReference dependent, size_t elementIndicesOfDependent[], fmi3ValueReference independents[], size_t elementIndicesOfIndependents[], fmi3DependencyKind dependencyKinds[], size_t nDependencies)
{ (void)instance; (void)dependent; (void)elementIndicesOfDependent; (void)independents; (void)elementIndicesOfIndependents; (void)dependencyKinds; (void)nDependencies; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetFMUState
fmi3Status fmi3GetFMUState(fmi3Instance instance, fmi3FMUState* FMUState)
{ (void)instance; (void)FMUState; return fmi3Error; }
#endif

#ifndef FMI3_HAS_SetFMUState
fmi3Status fmi3SetFMUState(fmi3Instance instance, fmi3FMUState FMUState)
{ (void)instance; (void)FMUState; return fmi3Error; }
#endif

#ifndef FMI3_HAS_FreeFMUState
fmi3Status fmi3FreeFMUState(fmi3Instance instance, fmi3FMUState* FMUState)
{ (void)instance; (void)FMUState; return fmi3Error; }
#endif

#ifndef FMI3_HAS_SerializedFMUStateSize
fmi3Status fmi3SerializedFMUStateSize(fmi3Instance instance, fmi3FMUState FMUState, size_t* size)
{ (void)instance; (void)FMUState; (void)size; return fmi3Error; }
#endif

#ifndef FMI3_HAS_SerializeFMUState
fmi3Status fmi3SerializeFMUState(fmi3Instance instance, fmi3FMUState FMUState, fmi3Byte serializedState[], size_t size)
{ (void)instance; (void)FMUState; (void)serializedState; (void)size; return fmi3Error; }
#endif

#ifndef FMI3_HAS_DeserializeFMUState
fmi3Status fmi3DeserializeFMUState(fmi3Instance instance, const fmi3Byte serializedState[], size_t size, fmi3FMUState* FMUState)
{ (void)instance; (void)serializedState; (void)size; (void)FMUState; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetDirectionalDerivative
fmi3Status fmi3GetDirectionalDerivative(fmi3Instance instance, const fmi3ValueReference unknowns[], size_t nUnknowns, const fmi3ValueReference knowns[], size_t nKnowns, const fmi3Float64 seed[], size_t nSeed, fmi3Float64 sensitivity[], size_t nSensitivity)
{ (void)instance; (void)unknowns; (void)nUnknowns; (void)knowns; (void)nKnowns; (void)seed; (void)nSeed; (void)sensitivity; (void)nSensitivity; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetAdjointDerivative
fmi3Status fmi3GetAdjointDerivative(fmi3Instance instance, const fmi3ValueReference unknowns[], size_t nUnknowns, const fmi3ValueReference knowns[], size_t nKnowns, const fmi3Float64 seed[], size_t nSeed, fmi3Float64 sensitivity[], size_t nSensitivity)
{ (void)instance; (void)unknowns; (void)nUnknowns; (void)knowns; (void)nKnowns; (void)seed; (void)nSeed; (void)sensitivity; (void)nSensitivity; return fmi3Error; }
#endif

#ifndef FMI3_HAS_EnterConfigurationMode
fmi3Status fmi3EnterConfigurationMode(fmi3Instance instance)
{ (void)instance; return fmi3Error; }
#endif

#ifndef FMI3_HAS_ExitConfigurationMode
fmi3Status fmi3ExitConfigurationMode(fmi3Instance instance)
{ (void)instance; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetIntervalDecimal
fmi3Status fmi3GetIntervalDecimal(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, fmi3Float64 intervals[], fmi3IntervalQualifier qualifiers[])
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)intervals; (void)qualifiers; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetIntervalFraction
fmi3Status fmi3GetIntervalFraction(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, fmi3UInt64 counters[], fmi3UInt64 resolutions[], fmi3IntervalQualifier qualifiers[])
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)counters; (void)resolutions; (void)qualifiers; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetShiftDecimal
fmi3Status fmi3GetShiftDecimal(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, fmi3Float64 shifts[])
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)shifts; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetShiftFraction
fmi3Status fmi3GetShiftFraction(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, fmi3UInt64 counters[], fmi3UInt64 resolutions[])
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)counters; (void)resolutions; return fmi3Error; }
#endif

#ifndef FMI3_HAS_SetIntervalDecimal
fmi3Status fmi3SetIntervalDecimal(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, const fmi3Float64 intervals[])
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)intervals; return fmi3Error; }
#endif

#ifndef FMI3_HAS_SetIntervalFraction
fmi3Status fmi3SetIntervalFraction(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, const fmi3UInt64 counters[], const fmi3UInt64 resolutions[])
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)counters; (void)resolutions; return fmi3Error; }
#endif

#ifndef FMI3_HAS_SetShiftDecimal
fmi3Status fmi3SetShiftDecimal(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, const fmi3Float64 shifts[])
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)shifts; return fmi3Error; }
#endif

#ifndef FMI3_HAS_SetShiftFraction
fmi3Status fmi3SetShiftFraction(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, const fmi3UInt64 counters[], const fmi3UInt64 resolutions[])
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)counters; (void)resolutions; return fmi3Error; }
#endif

#ifndef FMI3_HAS_EvaluateDiscreteStates
fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance instance)
{ (void)instance; return fmi3Error; }
#endif

#ifndef FMI3_HAS_UpdateDiscreteStates
fmi3Status fmi3UpdateDiscreteStates(fmi3Instance instance, fmi3Boolean* discreteStatesNeedUpdate, fmi3Boolean* terminateSimulation, fmi3Boolean* nominalsOfContinuousStatesChanged, fmi3Boolean* valuesOfContinuousStatesChanged, fmi3Boolean* nextEventTimeDefined, fmi3Float64* nextEventTime)
{ (void)instance; (void)discreteStatesNeedUpdate; (void)terminateSimulation; (void)nominalsOfContinuousStatesChanged; (void)valuesOfContinuousStatesChanged; (void)nextEventTimeDefined; (void)nextEventTime; return fmi3Error; }
#endif

#ifndef FMI3_HAS_EnterContinuousTimeMode
fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance instance)
{ (void)instance; return fmi3Error; }
#endif

#ifndef FMI3_HAS_CompletedIntegratorStep
fmi3Status fmi3CompletedIntegratorStep(fmi3Instance instance, fmi3Boolean noSetFMUStatePriorToCurrentPoint, fmi3Boolean* enterEventMode, fmi3Boolean* terminateSimulation)
{ (void)instance; (void)noSetFMUStatePriorToCurrentPoint; (void)enterEventMode; (void)terminateSimulation; return fmi3Error; }
#endif

#ifndef FMI3_HAS_SetTime
fmi3Status fmi3SetTime(fmi3Instance instance, fmi3Float64 time)
{ (void)instance; (void)time; return fmi3Error; }
#endif

#ifndef FMI3_HAS_SetContinuousStates
fmi3Status fmi3SetContinuousStates(fmi3Instance instance, const fmi3Float64 continuousStates[], size_t nContinuousStates)
{ (void)instance; (void)continuousStates; (void)nContinuousStates; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetContinuousStateDerivatives
fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance instance, fmi3Float64 derivatives[], size_t nContinuousStates)
{ (void)instance; (void)derivatives; (void)nContinuousStates; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetEventIndicators
fmi3Status fmi3GetEventIndicators(fmi3Instance instance, fmi3Float64 eventIndicators[], size_t nEventIndicators)
{ (void)instance; (void)eventIndicators; (void)nEventIndicators; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetContinuousStates
fmi3Status fmi3GetContinuousStates(fmi3Instance instance, fmi3Float64 continuousStates[], size_t nContinuousStates)
{ (void)instance; (void)continuousStates; (void)nContinuousStates; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetNominalsOfContinuousStates
fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance instance, fmi3Float64 nominals[], size_t nContinuousStates)
{ (void)instance; (void)nominals; (void)nContinuousStates; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetNumberOfEventIndicators
fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance instance, size_t* nEventIndicators)
{ (void)instance; (void)nEventIndicators; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetNumberOfContinuousStates
fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance instance, size_t* nContinuousStates)
{ (void)instance; (void)nContinuousStates; return fmi3Error; }
#endif

#ifndef FMI3_HAS_EnterStepMode
fmi3Status fmi3EnterStepMode(fmi3Instance instance)
{ (void)instance; return fmi3Error; }
#endif

#ifndef FMI3_HAS_GetOutputDerivatives
fmi3Status fmi3GetOutputDerivatives(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, const fmi3Int32 orders[], fmi3Float64 values[], size_t nValues)
{ (void)instance; (void)valueReferences; (void)nValueReferences; (void)orders; (void)values; (void)nValues; return fmi3Error; }
#endif

#ifndef FMI3_HAS_DoStep
fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 currentCommunicationPoint, fmi3Float64 communicationStepSize, fmi3Boolean noSetFMUStatePriorToCurrentPoint, fmi3Boolean* eventHandlingNeeded, fmi3Boolean* terminateSimulation, fmi3Boolean* earlyReturn, fmi3Float64* lastSuccessfulTime)
{ (void)instance; (void)currentCommunicationPoint; (void)communicationStepSize; (void)noSetFMUStatePriorToCurrentPoint; (void)eventHandlingNeeded; (void)terminateSimulation; (void)earlyReturn; (void)lastSuccessfulTime; return fmi3Error; }
#endif

#ifndef FMI3_HAS_ActivateModelPartition
fmi3Status fmi3ActivateModelPartition(fmi3Instance instance, fmi3ValueReference clockReference, fmi3Float64 activationTime)
{ (void)instance; (void)clockReference; (void)activationTime; return fmi3Error; }
#endif

#endif
