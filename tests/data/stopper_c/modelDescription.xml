<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Stopper" guid="{8a3f6d21-4b5c-4e9a-b7d2-6c1e0f9a2b02}"
    description="Ends the simulation itself at stop_at (fmi2Discard, fmi2Terminated), for the master's tests"
    variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Stopper" canHandleVariableCommunicationStepSize="true">
    <SourceFiles><File name="stopper.c"/></SourceFiles>
  </CoSimulation>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="stop_at" valueReference="0" causality="parameter" variability="fixed" description="time at which the FMU ends the simulation"><Real start="0.5"/></ScalarVariable>
    <ScalarVariable name="t" valueReference="1" causality="output" variability="continuous" initial="exact" description="the time the FMU has reached"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="steps" valueReference="10" causality="output" variability="discrete" initial="exact" description="calls of fmi2DoStep"><Integer start="0"/></ScalarVariable>
    <ScalarVariable name="discard_only" valueReference="30" causality="parameter" variability="fixed" description="at stop_at, return fmi2Discard without asking to terminate"><Boolean start="false"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="2"/><Unknown index="3"/></Outputs>
  </ModelStructure>
</fmiModelDescription>
