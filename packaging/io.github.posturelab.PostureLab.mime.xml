<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!-- The scene file type: JSON whose "format" is "posturelab-scene" (docs/design.md section 4). -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-posturelab-scene">
    <comment>PostureLab scene</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="application-json"/>
    <glob pattern="*.plab.json" weight="60"/>
    <magic priority="80">
      <match type="string" value="&quot;posturelab-scene&quot;" offset="0:512"/>
    </magic>
  </mime-type>
</mime-info>
