<?xml version="1.0" encoding="UTF-8"?>
<!-- A bad TORCS track for Redline's import tests: segment s2's type is not str, lft or rgt. -->
<params name="bad" type="trackdef" mode="mw">
  <section name="Main Track">
    <attnum name="width" unit="m" val="10"/>
    <section name="Track Segments">
      <section name="s1"><attstr name="type" val="str"/><attnum name="lg" unit="m" val="100"/></section>
      <section name="s2">
        <attstr name="type" val="hairpin"/>
        <attnum name="radius" unit="m" val="20"/>
      </section>
    </section>
  </section>
</params>
