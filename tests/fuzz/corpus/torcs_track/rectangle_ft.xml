<?xml version="1.0" encoding="UTF-8"?>
<!-- A test track for Redline's TORCS import: rectangle.xml's shape in feet (100 ft straights,
     50 ft radius turns, 30 ft wide), without its elevation. TORCS's foot is 0.304801 m. -->
<params name="rectangle-ft" type="trackdef" mode="mw">
  <section name="Main Track">
    <attnum name="width" unit="ft" val="30"/>
    <section name="Track Segments">
      <section name="s1"><attstr name="type" val="str"/><attnum name="lg" unit="ft" val="100"/></section>
      <section name="t1"><attstr name="type" val="rgt"/><attnum name="radius" unit="ft" val="50"/><attnum name="arc" unit="deg" val="90"/></section>
      <section name="s2"><attstr name="type" val="str"/><attnum name="lg" unit="ft" val="100"/></section>
      <section name="t2"><attstr name="type" val="rgt"/><attnum name="radius" unit="ft" val="50"/><attnum name="arc" unit="rad" val="1.5707963267948966"/></section>
      <section name="s3"><attstr name="type" val="str"/><attnum name="lg" unit="ft" val="100"/></section>
      <section name="t3"><attstr name="type" val="rgt"/><attnum name="radius" unit="ft" val="50"/><attnum name="arc" unit="deg" val="90"/></section>
      <section name="s4"><attstr name="type" val="str"/><attnum name="lg" unit="ft" val="100"/></section>
      <section name="t4"><attstr name="type" val="rgt"/><attnum name="radius" unit="ft" val="50"/><attnum name="arc" unit="deg" val="90"/></section>
    </section>
  </section>
</params>
