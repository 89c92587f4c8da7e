<?xml version="1.0" encoding="UTF-8"?>
<!-- A test track for Redline's TORCS import: spirals. Twice over, a 50 m straight, a left spiral
     tightening from radius 100 m to 50 m over 90 degrees and one opening from 50 m to 100 m over
     the next 90 degrees, each built of 10 profile steps. Each half turns 180 degrees, so the second
     half is the first turned half way round, and the lap closes. 8 m wide. -->
<params name="spiral" type="trackdef" mode="mw">
  <section name="Main Track">
    <attnum name="width" unit="m" val="8"/>
    <section name="Track Segments">
      <section name="a straight"><attstr name="type" val="str"/><attnum name="lg" unit="m" val="50"/></section>
      <section name="a in">
        <attstr name="type" val="lft"/>
        <attnum name="radius" unit="m" val="100"/>
        <attnum name="end radius" unit="m" val="50"/>
        <attnum name="arc" unit="deg" val="90"/>
        <attnum name="profil steps" val="10"/>
      </section>
      <section name="a out">
        <attstr name="type" val="lft"/>
        <attnum name="radius" unit="m" val="50"/>
        <attnum name="end radius" unit="m" val="100"/>
        <attnum name="arc" unit="deg" val="90"/>
        <attnum name="profil steps" val="10"/>
      </section>
      <section name="b straight"><attstr name="type" val="str"/><attnum name="lg" unit="m" val="50"/></section>
      <section name="b in">
        <attstr name="type" val="lft"/>
        <attnum name="radius" unit="m" val="100"/>
        <attnum name="end radius" unit="m" val="50"/>
        <attnum name="arc" unit="deg" val="90"/>
        <attnum name="profil steps" val="10"/>
      </section>
      <section name="b out">
        <attstr name="type" val="lft"/>
        <attnum name="radius" unit="m" val="50"/>
        <attnum name="end radius" unit="m" val="100"/>
        <attnum name="arc" unit="deg" val="90"/>
        <attnum name="profil steps" val="10"/>
      </section>
    </section>
  </section>
</params>
