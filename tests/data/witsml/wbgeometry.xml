<?xml version="1.0" encoding="UTF-8"?>
<wbGeometrys xmlns="http://www.witsml.org/schemas/1series" version="1.4.1.1">
  <wbGeometry uidWell="w1" uidWellbore="b1" uid="g1">
    <wbGeometrySection uid="c1"><typeHoleCasing>casing</typeHoleCasing><mdTop uom="m">0</mdTop><mdBottom uom="m">1200</mdBottom><idSection uom="in">8.535</idSection><odSection uom="in">9.625</odSection></wbGeometrySection>
    <wbGeometrySection uid="o1"><typeHoleCasing>open hole</typeHoleCasing><mdTop uom="m">1200</mdTop><mdBottom uom="m">1500</mdBottom><idSection uom="in">8.5</idSection></wbGeometrySection>
  </wbGeometry>
</wbGeometrys>
