<?xml version="1.0" encoding="UTF-8"?>
<trajectorys xmlns="http://www.witsml.org/schemas/1series" version="1.4.1.1">
  <trajectory uidWell="w1" uidWellbore="b1" uid="t1">
    <name>test trajectory</name>
    <aziRef>true north</aziRef>
    <trajectoryStation uid="s0"><md uom="m">0</md><tvd uom="m">0</tvd><incl uom="rad">0</incl><azi uom="rad">0</azi></trajectoryStation>
  </trajectory>
</trajectorys>
