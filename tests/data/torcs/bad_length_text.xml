<?xml version="1.0" encoding="UTF-8"?>
<!-- A bad TORCS track for Redline's import tests: straight s1's length is not a number. -->
<params name="bad" type="trackdef" mode="mw">
  <section name="Main Track">
    <attnum name="width" unit="m" val="10"/>
    <section name="Track Segments">
      <section name="s1">
        <attstr name="type" val="str"/>
        <attnum name="lg" unit="m" val="ten"/>
      </section>
    </section>
  </section>
</params>
