<?xml version="1.0" encoding="UTF-8"?>
<!-- A bad TORCS track for Redline's import tests: turn t1's radius is negative. -->
<params name="bad" type="trackdef" mode="mw">
  <section name="Main Track">
    <attnum name="width" unit="m" val="10"/>
    <section name="Track Segments">
      <section name="s1"><attstr name="type" val="str"/><attnum name="lg" unit="m" val="100"/></section>
      <section name="t1">
        <attstr name="type" val="rgt"/>
        <attnum name="radius" unit="m" val="-50"/>
        <attnum name="arc" unit="deg" val="90"/>
      </section>
    </section>
  </section>
</params>
