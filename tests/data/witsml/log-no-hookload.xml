<?xml version="1.0" encoding="UTF-8"?>
<logs xmlns="http://www.witsml.org/schemas/1series" version="1.4.1.1">
  <log uidWell="w1" uidWellbore="b1" uid="L1">
    <name>TestTime</name><indexType>date time</indexType><indexCurve>Time</indexCurve><nullValue>-999.25</nullValue>
    <logData><mnemonicList>Time,BITDEP</mnemonicList><unitList>unitless,m</unitList>
      <data>2016-10-05T01:00:00.000Z,1000</data>
      <data>2016-10-05T01:00:15.000Z,1003</data>
    </logData>
  </log>
</logs>
