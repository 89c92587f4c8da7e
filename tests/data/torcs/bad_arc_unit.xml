<?xml version="1.0" encoding="UTF-8"?>
<!-- A bad TORCS track for Redline's import tests: turn t1's arc is given in metres. -->
<params name="bad" type="trackdef" mode="mw">
  <section name="Main Track">
    <attnum name="width" unit="m" val="10"/>
    <section name="Track Segments">
      <section name="t1">
        <attstr name="type" val="lft"/>
        <attnum name="radius" unit="m" val="50"/>
        <attnum name="arc" unit="m" val="90"/>
      </section>
    </section>
  </section>
</params>
