<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Crasher" guid="{7b2e5c4a-91d3-4f0e-a8c6-3e5d1f2a9b47}"
    description="level' = gain; once gain > 1.5 and level > threshold, fmi2DoStep fails the way mode says: for the master's crash-isolation tests"
    variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Crasher" canHandleVariableCommunicationStepSize="true">
    <SourceFiles><File name="crasher.c"/></SourceFiles>
  </CoSimulation>
  <ModelVariables>
    <ScalarVariable name="gain" valueReference="0" causality="parameter" variability="fixed"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="threshold" valueReference="1" causality="parameter" variability="fixed"><Real start="0.49"/></ScalarVariable>
    <ScalarVariable name="level" valueReference="2" causality="output" variability="continuous" initial="exact"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="mode" valueReference="0" causality="parameter" variability="fixed" description="1 SIGSEGV (null pointer), 2 abort(), 3 exit(3), 4 hang, 5 stack overflow, 6 fmi2Error, 7 level NaN"><Integer start="1" min="1" max="7"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="3"/></Outputs>
  </ModelStructure>
</fmiModelDescription>
