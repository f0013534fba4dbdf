<?xml version="1.0" encoding="UTF-8"?>
<Trajectory xmlns="http://www.energistics.org/energyml/data/witsmlv2" schemaVersion="2.0" uuid="x">
  <Citation><Title>a WITSML 2.0 trajectory</Title></Citation>
</Trajectory>
