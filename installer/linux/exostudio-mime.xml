<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-exostudio-project">
    <comment>Exo Studio project</comment>
    <sub-class-of type="application/json"/>
    <glob pattern="*.exoproj"/>
    <icon name="exostudio"/>
  </mime-type>
</mime-info>
