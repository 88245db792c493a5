<?xml version="1.0" encoding="UTF-8"?>
<fmiBuildDescription fmiVersion="3.0">
  <BuildConfiguration modelIdentifier="AUVPlantC3">
    <SourceFileSet language="C99">
      <SourceFile name="auvplant3.c"/>
    </SourceFileSet>
  </BuildConfiguration>
</fmiBuildDescription>
