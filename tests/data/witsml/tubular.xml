<?xml version="1.0" encoding="UTF-8"?>
<tubulars xmlns="http://www.witsml.org/schemas/1series" version="1.4.1.1">
  <tubular uidWell="w1" uidWellbore="b1" uid="tub1">
    <name>test string</name>
    <tubularComponent uid="k2"><typeTubularComp>drill pipe</typeTubularComp><sequence>2</sequence><id uom="in">4.276</id><od uom="in">5</od><len uom="m">1100</len><wtPerLen uom="kg/m">29.0</wtPerLen></tubularComponent>
    <tubularComponent uid="k1"><typeTubularComp>heavy weight drill pipe</typeTubularComp><sequence>1</sequence><id uom="in">3</id><od uom="in">5</od><len uom="m">300</len></tubularComponent>
  </tubular>
</tubulars>
