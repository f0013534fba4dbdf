<?xml version="1.0" encoding="UTF-8"?>
<bhaRuns xmlns="http://www.witsml.org/schemas/1series" version="1.4.1.1">
  <bhaRun uidWell="w1" uidWellbore="b1" uid="r1"><name>run 1</name><tubular uidRef="tub1">test string</tubular><dTimStart>2016-10-05T00:00:00.000Z</dTimStart><dTimStop>2016-10-06T00:00:00.000Z</dTimStop></bhaRun>
</bhaRuns>
