<?xml version="1.0" encoding="UTF-8"?>
<!-- A bad TORCS track for Redline's import tests: rectangle.xml with its third straight 90 m
     long instead of 100 m, so the lap ends 10 m short of its start. -->
<!DOCTYPE params SYSTEM "../../../src/libs/tgf/params.dtd" [
<!-- general definitions for tracks -->
<!ENTITY default-surfaces SYSTEM "../../../data/tracks/surfaces.xml">
<!ENTITY default-objects SYSTEM "../../../data/tracks/objects.xml">
]>

<params name="rectangle" type="trackdef" mode="mw">
  <section name="Surfaces">
    &default-surfaces;
  </section>
  <section name="Header">
    <attstr name="name" val="Test Rectangle"/>
    <attstr name="category" val="road"/>
    <attnum name="version" val="4"/>
  </section>
  <section name="Main Track">
    <attnum name="width" unit="m" val="10.0"/>
    <attstr name="surface" val="asphalt"/>
    <section name="Track Segments">
      <section name="s1">
        <attstr name="type" val="str"/>
        <attnum name="lg" unit="m" val="100"/>
        <attnum name="grade" unit="%" val="5"/>
      </section>
      <section name="t1">
        <attstr name="type" val="rgt"/>
        <attnum name="radius" unit="m" val="50"/>
        <attnum name="arc" unit="deg" val="90"/>
        <attnum name="banking end" unit="deg" val="6"/>
      </section>
      <section name="s2">
        <attstr name="type" val="str"/>
        <attnum name="lg" unit="m" val="100"/>
        <attnum name="grade" unit="%" val="0"/>
      </section>
      <section name="t2">
        <attstr name="type" val="rgt"/>
        <attnum name="radius" unit="m" val="50"/>
        <attnum name="arc" unit="deg" val="90"/>
        <attnum name="banking end" unit="deg" val="0"/>
      </section>
      <section name="s3">
        <attstr name="type" val="str"/>
        <attnum name="lg" unit="m" val="90"/>
        <attnum name="z end" unit="m" val="0"/>
      </section>
      <section name="t3">
        <attstr name="type" val="rgt"/>
        <attnum name="radius" unit="m" val="50"/>
        <attnum name="arc" unit="deg" val="90"/>
      </section>
      <section name="s4">
        <attstr name="type" val="str"/>
        <attnum name="lg" unit="m" val="100"/>
      </section>
      <section name="t4">
        <attstr name="type" val="rgt"/>
        <attnum name="radius" unit="m" val="50"/>
        <attnum name="arc" unit="deg" val="90"/>
      </section>
    </section>
  </section>
  <section name="Objects">
    &default-objects;
  </section>
</params>
