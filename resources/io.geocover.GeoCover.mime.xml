<?xml version="1.0" encoding="UTF-8"?>
<!-- The GeoCover project file (.cppproj): versioned JSON, found by its extension or by the
     "format": "geocover-project" member near its start (keys are written sorted). -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-geocover-project">
    <comment>GeoCover project</comment>
    <sub-class-of type="application/json"/>
    <icon name="io.geocover.GeoCover"/>
    <glob pattern="*.cppproj"/>
    <magic priority="60">
      <match type="string" value="&quot;geocover-project&quot;" offset="0:4096"/>
    </magic>
  </mime-type>
</mime-info>
