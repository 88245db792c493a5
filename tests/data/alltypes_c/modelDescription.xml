<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="AllTypes" guid="{5e0b7a52-7c1e-4f0a-9d7e-3b2a8c4d1e01}"
    description="Every FMI 2.0 type as parameter, input and output, for the master's tests"
    variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="AllTypes" canHandleVariableCommunicationStepSize="true">
    <SourceFiles><File name="alltypes.c"/></SourceFiles>
  </CoSimulation>
  <TypeDefinitions>
    <SimpleType name="Mode">
      <Enumeration>
        <Item name="Off" value="1"/>
        <Item name="Slow" value="2"/>
        <Item name="Fast" value="3"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="0.1" stepSize="0.01"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="r_param" valueReference="0" causality="parameter" variability="fixed"><Real start="1.5" min="-10" max="10"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="r_in" valueReference="1" causality="input" variability="continuous"><Real start="0"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="r_out" valueReference="2" causality="output" variability="continuous" initial="calculated" description="r_param * r_in"><Real/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="r_state" valueReference="3" causality="output" variability="continuous" initial="exact" description="integral of r_in, from its start value"><Real start="0"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="r_calc" valueReference="4" causality="calculatedParameter" variability="fixed" initial="calculated" description="2 r_param"><Real/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="r_const" valueReference="5" causality="output" variability="constant" initial="exact"><Real start="42"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="i_param" valueReference="10" causality="parameter" variability="fixed"><Integer start="3" min="0" max="100"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="i_in" valueReference="11" causality="input" variability="discrete"><Integer start="0"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="i_out" valueReference="12" causality="output" variability="discrete" initial="calculated" description="i_param + i_in"><Integer/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="e_param" valueReference="20" causality="parameter" variability="fixed"><Enumeration declaredType="Mode" start="2"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="e_in" valueReference="21" causality="input" variability="discrete"><Enumeration declaredType="Mode" start="1"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="e_out" valueReference="22" causality="output" variability="discrete" initial="calculated" description="e_in"><Enumeration declaredType="Mode"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="b_param" valueReference="30" causality="parameter" variability="fixed"><Boolean start="false"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="b_in" valueReference="31" causality="input" variability="discrete"><Boolean start="false"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="b_out" valueReference="32" causality="output" variability="discrete" initial="calculated" description="b_param xor b_in"><Boolean/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="s_param" valueReference="40" causality="parameter" variability="fixed"><String start="p"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="s_in" valueReference="41" causality="input" variability="discrete"><String start=""/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="s_out" valueReference="42" causality="output" variability="discrete" initial="calculated" description="s_param:s_in"><String/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3"/><Unknown index="4"/><Unknown index="6"/><Unknown index="9"/>
      <Unknown index="12"/><Unknown index="15"/><Unknown index="18"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3"/><Unknown index="5"/><Unknown index="9"/><Unknown index="12"/>
      <Unknown index="15"/><Unknown index="18"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
