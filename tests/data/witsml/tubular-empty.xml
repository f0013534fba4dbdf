<?xml version="1.0" encoding="UTF-8"?>
<tubulars xmlns="http://www.witsml.org/schemas/1series" version="1.4.1.1">
  <tubular uidWell="w1" uidWellbore="b1" uid="tub1">
    <name>test string</name>
  </tubular>
</tubulars>
