<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>MemoryErrorDialog</name>
    <message>
        <source>Not simulated</source>
        <translation>Nicht simuliert</translation>
    </message>
    <message>
        <source>This run needs more memory than a run in the workbench may use.</source>
        <translation>Dieser Lauf braucht mehr Speicher, als ein Lauf in der Werkbank belegen darf.</translation>
    </message>
    <message>
        <source>It needs ≈ %1 (a trace of %2 rows × %3 values); a run may use %4.</source>
        <translation>Er braucht ≈ %1 (ein Verlauf von %2 Zeilen × %3 Werten); ein Lauf darf %4 belegen.</translation>
    </message>
    <message>
        <source>The machine ran out of memory for it.</source>
        <translation>Der Rechner hatte dafür nicht genug Speicher.</translation>
    </message>
    <message>
        <source>Each row is one step: a larger Step dt (Properties ▸ Simulation), a shorter Duration T (Properties ▸ Timing) or fewer Links n (Properties ▸ Arm) makes the run smaller.</source>
        <translation>Jede Zeile ist ein Schritt: ein größerer Zeitschritt dt (Eigenschaften ▸ Simulation), eine kürzere Dauer T (Eigenschaften ▸ Zeitverlauf) oder weniger Glieder n (Eigenschaften ▸ Arm) machen den Lauf kleiner.</translation>
    </message>
    <message>
        <source>Use dt = %1 s</source>
        <translation>dt = %1 s verwenden</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>Current view</source>
        <translation>Aktuelle Ansicht</translation>
    </message>
    <message>
        <source>Fit the scene</source>
        <translation>Szene einpassen</translation>
    </message>
    <message>
        <source>View:</source>
        <translation>Ansicht:</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>λ = (%1, %2, %3) rad</source>
        <translation>λ = (%1, %2, %3) rad</translation>
    </message>
    <message>
        <source>Draw tip path</source>
        <translation>Spitzenpfad zeichnen</translation>
    </message>
    <message>
        <source># Not in the guide

`%1` is not part of the user guide built into the program.
</source>
        <translation># Nicht im Handbuch

`%1` gehört nicht zum eingebauten Benutzerhandbuch.
</translation>
    </message>
    <message>
        <source>&lt;html&gt;&lt;head&gt;&lt;title&gt;Not in the guide&lt;/title&gt;&lt;/head&gt;&lt;body&gt;&lt;h1&gt;Not in the guide&lt;/h1&gt;&lt;p&gt;&lt;code&gt;%1&lt;/code&gt; is not part of the user guide built into the program.&lt;/p&gt;&lt;/body&gt;&lt;/html&gt;</source>
        <translation>&lt;html&gt;&lt;head&gt;&lt;title&gt;Nicht im Handbuch&lt;/title&gt;&lt;/head&gt;&lt;body&gt;&lt;h1&gt;Nicht im Handbuch&lt;/h1&gt;&lt;p&gt;&lt;code&gt;%1&lt;/code&gt; gehört nicht zum eingebauten Benutzerhandbuch.&lt;/p&gt;&lt;/body&gt;&lt;/html&gt;</translation>
    </message>
    <message>
        <source>joint %1</source>
        <translation>Gelenk %1</translation>
    </message>
</context>
<context>
    <name>SceneCommands</name>
    <message>
        <source>Move obstacle</source>
        <translation>Hindernis verschieben</translation>
    </message>
    <message>
        <source>Resize obstacle</source>
        <translation>Hindernisgröße ändern</translation>
    </message>
    <message>
        <source>Rotate obstacle</source>
        <translation>Hindernis drehen</translation>
    </message>
    <message>
        <source>Move polygon vertex</source>
        <translation>Polygonecke verschieben</translation>
    </message>
    <message>
        <source>Edit obstacle</source>
        <translation>Hindernis bearbeiten</translation>
    </message>
    <message>
        <source>Delete obstacle</source>
        <translation>Hindernis löschen</translation>
    </message>
    <message>
        <source>Move waypoint %1</source>
        <translation>Stützpunkt %1 verschieben</translation>
    </message>
    <message>
        <source>Insert waypoint</source>
        <translation>Stützpunkt einfügen</translation>
    </message>
    <message>
        <source>Delete waypoint %1</source>
        <translation>Stützpunkt %1 löschen</translation>
    </message>
    <message>
        <source>Reorder waypoints</source>
        <translation>Stützpunkte umordnen</translation>
    </message>
    <message>
        <source>Set controller to %1</source>
        <translation>Regler auf %1 setzen</translation>
    </message>
    <message>
        <source>Set Kp to %1</source>
        <translation>Kp auf %1 setzen</translation>
    </message>
    <message>
        <source>Set Kv to %1</source>
        <translation>Kv auf %1 setzen</translation>
    </message>
    <message>
        <source>Set timing profile to %1</source>
        <translation>Zeitprofil auf %1 setzen</translation>
    </message>
    <message>
        <source>Set duration to %1 s</source>
        <translation>Dauer auf %1 s setzen</translation>
    </message>
    <message>
        <source>Set path interpolation to %1</source>
        <translation>Pfadinterpolation auf %1 setzen</translation>
    </message>
    <message>
        <source>Set time step to %1 s</source>
        <translation>Zeitschritt auf %1 s setzen</translation>
    </message>
    <message>
        <source>Set integrator to %1</source>
        <translation>Integrator auf %1 setzen</translation>
    </message>
    <message>
        <source>Set plant to %1</source>
        <translation>Strecke auf %1 setzen</translation>
    </message>
    <message>
        <source>Set number of links to %1</source>
        <translation>Anzahl der Glieder auf %1 setzen</translation>
    </message>
    <message>
        <source>Set link length to %1 m</source>
        <translation>Gliedlänge auf %1 m setzen</translation>
    </message>
    <message>
        <source>Set link mass to %1 kg</source>
        <translation>Gliedmasse auf %1 kg setzen</translation>
    </message>
    <message>
        <source>Set gravity to %1 m/s²</source>
        <translation>Schwerkraft auf %1 m/s² setzen</translation>
    </message>
    <message>
        <source>Remove torque limit</source>
        <translation>Drehmomentgrenze entfernen</translation>
    </message>
    <message>
        <source>Set torque limit to %1 N·m</source>
        <translation>Drehmomentgrenze auf %1 N·m setzen</translation>
    </message>
    <message>
        <source>Remove speed limit</source>
        <translation>Geschwindigkeitsgrenze entfernen</translation>
    </message>
    <message>
        <source>Set speed limit to %1 rad/s</source>
        <translation>Geschwindigkeitsgrenze auf %1 rad/s setzen</translation>
    </message>
    <message>
        <source>Set torque fraction to %1</source>
        <translation>Drehmomentanteil auf %1 setzen</translation>
    </message>
    <message>
        <source>Set gains Kp %1, Kv %2</source>
        <translation>Verstärkungen auf Kp %1, Kv %2 setzen</translation>
    </message>
    <message>
        <source>Set joint %1 torque limit to %2 N·m</source>
        <translation>Drehmomentgrenze von Gelenk %1 auf %2 N·m setzen</translation>
    </message>
    <message>
        <source>Set joint %1 speed limit to %2 rad/s</source>
        <translation>Geschwindigkeitsgrenze von Gelenk %1 auf %2 rad/s setzen</translation>
    </message>
</context>
<context>
    <name>WorkbenchRetime</name>
    <message>
        <source>the workbench retimes a time-optimal path at every edit and times at most %1 links; this scene would have %2. Use fewer links or another timing profile, or posturelab-cli retime for the fastest timing</source>
        <translation>die Werkbank berechnet einen zeitoptimalen Pfad bei jeder Änderung neu und plant höchstens %1 Glieder zeitoptimal; diese Szene hätte %2. Verwenden Sie weniger Glieder oder einen anderen Zeitverlauf, oder posturelab-cli retime für den schnellsten Zeitverlauf</translation>
    </message>
</context>
<context>
    <name>posturelab::DisplayName</name>
    <message>
        <source>Feedforward</source>
        <translation>Vorsteuerung</translation>
    </message>
    <message>
        <source>PD</source>
        <translation>PD</translation>
    </message>
    <message>
        <source>Open loop</source>
        <translation>Ohne Rückführung</translation>
    </message>
    <message>
        <source>Computed torque</source>
        <translation>Computed Torque</translation>
    </message>
    <message>
        <source>Rigid body</source>
        <translation>Starrkörper</translation>
    </message>
    <message>
        <source>Box2D</source>
        <translation>Box2D</translation>
    </message>
    <message>
        <source>Explicit Euler</source>
        <translation>Explizites Euler-Verfahren</translation>
    </message>
    <message>
        <source>Semi-implicit Euler</source>
        <translation>Semi-implizites Euler-Verfahren</translation>
    </message>
    <message>
        <source>Runge–Kutta 4</source>
        <translation>Runge–Kutta 4</translation>
    </message>
    <message>
        <source>Bang-bang</source>
        <translation>Bang-Bang</translation>
    </message>
    <message>
        <source>Trapezoidal</source>
        <translation>Trapezförmig</translation>
    </message>
    <message>
        <source>Quintic</source>
        <translation>Quintisch</translation>
    </message>
    <message>
        <source>Time-optimal</source>
        <translation>Zeitoptimal</translation>
    </message>
    <message>
        <source>Cubic spline</source>
        <translation>Kubischer Spline</translation>
    </message>
    <message>
        <source>Linear</source>
        <translation>Linear</translation>
    </message>
    <message>
        <source>stable</source>
        <translation>stabil</translation>
    </message>
    <message>
        <source>marginal</source>
        <translation>grenzstabil</translation>
    </message>
    <message>
        <source>unstable</source>
        <translation>instabil</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::AnimationExportDialog</name>
    <message>
        <source>Export animation</source>
        <translation>Animation exportieren</translation>
    </message>
    <message>
        <source>Frame size:</source>
        <translation>Bildgröße:</translation>
    </message>
    <message>
        <source> fps</source>
        <translation> fps</translation>
    </message>
    <message>
        <source>Frame rate:</source>
        <translation>Bildrate:</translation>
    </message>
    <message>
        <source>Frames:</source>
        <translation>Bilder:</translation>
    </message>
    <message>
        <source>Also make animation.gif</source>
        <translation>Zusätzlich animation.gif erstellen</translation>
    </message>
    <message>
        <source>Written with the frames, 256 colours per frame (frame delay in whole 1/100 s, as GIF stores it)</source>
        <translation>Wird mit den Bildern geschrieben, 256 Farben je Bild (Bildverzögerung in ganzen 1/100 s, wie GIF sie speichert)</translation>
    </message>
    <message>
        <source>Folder:</source>
        <translation>Ordner:</translation>
    </message>
    <message>
        <source>Folder for the frames</source>
        <translation>Ordner für die Bilder</translation>
    </message>
    <message>
        <source>%1 (frame-%2 … %3 of %4 s)</source>
        <translation>%1 (frame-%2 … %3 von %4 s)</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::AnimationExporter</name>
    <message>
        <source>an animation export is already running</source>
        <translation>ein Animationsexport läuft bereits</translation>
    </message>
    <message>
        <source>there is no simulated run to animate</source>
        <translation>es gibt keinen simulierten Lauf zum Animieren</translation>
    </message>
    <message>
        <source>frame size %1 × %2 px: each side must be 1 … %3</source>
        <translation>Bildgröße %1 × %2 px: jede Seite muss 1 … %3 sein</translation>
    </message>
    <message>
        <source>frame rate %1 fps: must be %2 … %3</source>
        <translation>Bildrate %1 fps: muss %2 … %3 sein</translation>
    </message>
    <message>
        <source>cannot create folder %1</source>
        <translation>Ordner %1 kann nicht angelegt werden</translation>
    </message>
    <message>
        <source>%1 already holds %2 frame-*.png files</source>
        <translation>%1 enthält bereits %2 frame-*.png-Dateien</translation>
    </message>
    <message>
        <source>cannot remove the old frame %1</source>
        <translation>das alte Bild %1 kann nicht entfernt werden</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::AutosaveRecovery</name>
    <message>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <source>Recover unsaved changes</source>
        <translation>Ungespeicherte Änderungen wiederherstellen</translation>
    </message>
    <message>
        <source>PostureLab did not end cleanly and kept unsaved changes to %1 (autosaved %2).</source>
        <translation>PostureLab wurde nicht sauber beendet und hat ungespeicherte Änderungen an %1 aufbewahrt (automatisch gespeichert %2).</translation>
    </message>
    <message numerus="yes">
        <source>%n more autosaved scene(s) will be offered at the next start.</source>
        <translation>
            <numerusform>%n weitere automatisch gespeicherte Szene wird beim nächsten Start angeboten.</numerusform>
            <numerusform>%n weitere automatisch gespeicherte Szenen werden beim nächsten Start angeboten.</numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;Recover</source>
        <translation>&amp;Wiederherstellen</translation>
    </message>
    <message>
        <source>&amp;Discard</source>
        <translation>&amp;Verwerfen</translation>
    </message>
    <message>
        <source>&amp;Later</source>
        <translation>&amp;Später</translation>
    </message>
    <message>
        <source>Cannot recover</source>
        <translation>Wiederherstellung nicht möglich</translation>
    </message>
    <message>
        <source>The autosaved scene could not be read; it is kept.</source>
        <translation>Die automatisch gespeicherte Szene konnte nicht gelesen werden; sie bleibt erhalten.</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::Autosaver</name>
    <message>
        <source>Autosave failed: %1</source>
        <translation>Automatisches Speichern fehlgeschlagen: %1</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::BackgroundExport</name>
    <message>
        <source>Writing…</source>
        <translation>Schreibe…</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::BackgroundWorkBar</name>
    <message>
        <source>Ca&amp;ncel background work</source>
        <translation>Hintergrundarbeit a&amp;bbrechen</translation>
    </message>
    <message>
        <source>Esc</source>
        <translation>Esc</translation>
    </message>
    <message>
        <source>Stop the simulation or obstacle map in progress (Esc)</source>
        <translation>Die laufende Simulation oder Hinderniskarte anhalten (Esc)</translation>
    </message>
    <message>
        <source>Simulating</source>
        <translation>Simuliere</translation>
    </message>
    <message>
        <source>Obstacle map</source>
        <translation>Hinderniskarte</translation>
    </message>
    <message>
        <source>Simulation cancelled at t = %1 s</source>
        <translation>Simulation bei t = %1 s abgebrochen</translation>
    </message>
    <message>
        <source>Obstacle map %1 × %1</source>
        <translation>Hinderniskarte %1 × %1</translation>
    </message>
    <message>
        <source>Obstacle map cancelled: the map on display is of an earlier scene</source>
        <translation>Hinderniskarte abgebrochen: die angezeigte Karte gehört zu einer früheren Szene</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Stop this work; the result on display stays (Esc)</source>
        <translation>Diese Arbeit anhalten; das angezeigte Ergebnis bleibt (Esc)</translation>
    </message>
    <message>
        <source>Cancel %1</source>
        <translation>%1 abbrechen</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::HelpMenu</name>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;User guide</source>
        <translation>&amp;Benutzerhandbuch</translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation>&amp;Tastenkürzel</translation>
    </message>
    <message>
        <source>&amp;About PostureLab</source>
        <translation>Ü&amp;ber PostureLab</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>Über &amp;Qt</translation>
    </message>
    <message>
        <source>Workspace: move an obstacle or a handle</source>
        <translation>Arbeitsraum: ein Hindernis oder einen Anfasser verschieben</translation>
    </message>
    <message>
        <source>Drag</source>
        <translation>Ziehen</translation>
    </message>
    <message>
        <source>Workspace: move the selected waypoint&apos;s tip (α0 held)</source>
        <translation>Arbeitsraum: die Spitze des gewählten Stützpunkts verschieben (α0 fest)</translation>
    </message>
    <message>
        <source>Drag the tip handle</source>
        <translation>Den Spitzen-Anfasser ziehen</translation>
    </message>
    <message>
        <source>Workspace: swing α0, tip held (the redundancy)</source>
        <translation>Arbeitsraum: α0 schwenken, Spitze fest (die Redundanz)</translation>
    </message>
    <message>
        <source>Shift+Drag the tip handle</source>
        <translation>Umschalt+Ziehen am Spitzen-Anfasser</translation>
    </message>
    <message>
        <source>Workspace and posture space: zoom</source>
        <translation>Arbeitsraum und Haltungsraum: zoomen</translation>
    </message>
    <message>
        <source>Mouse wheel</source>
        <translation>Mausrad</translation>
    </message>
    <message>
        <source>Posture space: add a waypoint</source>
        <translation>Haltungsraum: einen Stützpunkt hinzufügen</translation>
    </message>
    <message>
        <source>Double-click</source>
        <translation>Doppelklick</translation>
    </message>
    <message>
        <source>Posture space: move a waypoint</source>
        <translation>Haltungsraum: einen Stützpunkt verschieben</translation>
    </message>
    <message>
        <source>Posture space: reorder waypoints</source>
        <translation>Haltungsraum: Stützpunkte umordnen</translation>
    </message>
    <message>
        <source>Right-click</source>
        <translation>Rechtsklick</translation>
    </message>
    <message>
        <source>Timeline: seek</source>
        <translation>Zeitleiste: springen</translation>
    </message>
    <message>
        <source>Click or drag</source>
        <translation>Klicken oder ziehen</translation>
    </message>
    <message>
        <source>&lt;h2&gt;PostureLab %1&lt;/h2&gt;&lt;p&gt;A workbench for curve-constrained hyper-redundant manipulators: planar arms of many links whose posture lies on a serpenoid curve, λ = (a1, a2, α0).&lt;/p&gt;&lt;p&gt;&lt;b&gt;Method:&lt;/b&gt; the posture space, the parameterized dynamics and the posture-space path-tracking feedforward controller (eq. 13–15) of the paper cited below, with PD, open-loop and computed-torque control for comparison.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Paper:&lt;/b&gt; %3&lt;/p&gt;&lt;p&gt;&lt;b&gt;License:&lt;/b&gt; GPL-3.0-or-later. PostureLab is free software: you can redistribute it and/or modify it under the terms of the GNU General Public License as published by the Free Software Foundation, either version 3 of the License, or (at your option) any later version. It comes with ABSOLUTELY NO WARRANTY.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Built with:&lt;/b&gt; %2.&lt;/p&gt;</source>
        <translation>&lt;h2&gt;PostureLab %1&lt;/h2&gt;&lt;p&gt;Eine Werkbank für kurvengebundene hyperredundante Manipulatoren: ebene Arme aus vielen Gliedern, deren Haltung auf einer Serpenoid-Kurve liegt, λ = (a1, a2, α0).&lt;/p&gt;&lt;p&gt;&lt;b&gt;Methode:&lt;/b&gt; der Haltungsraum, die parametrisierte Dynamik und der Vorsteuerungsregler für die Pfadverfolgung im Haltungsraum (Gl. 13–15) der unten zitierten Arbeit, zum Vergleich mit PD-Regelung, Steuerung ohne Rückführung und Computed-Torque-Regelung.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Arbeit:&lt;/b&gt; %3&lt;/p&gt;&lt;p&gt;&lt;b&gt;Lizenz:&lt;/b&gt; GPL-3.0-or-later. PostureLab ist freie Software: Sie können sie unter den Bedingungen der GNU General Public License, wie von der Free Software Foundation veröffentlicht, weitergeben und/oder verändern, entweder gemäß Version 3 der Lizenz oder (nach Ihrer Wahl) jeder späteren Version. Sie wird OHNE JEDE GEWÄHRLEISTUNG bereitgestellt.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Gebaut mit:&lt;/b&gt; %2.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>User guide</source>
        <translation>Benutzerhandbuch</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Zurück</translation>
    </message>
    <message>
        <source>Forward</source>
        <translation>Vor</translation>
    </message>
    <message>
        <source>Home</source>
        <translation>Startseite</translation>
    </message>
    <message>
        <source>PostureLab — User guide</source>
        <translation>PostureLab — Benutzerhandbuch</translation>
    </message>
    <message>
        <source>PostureLab — User guide — %1</source>
        <translation>PostureLab — Benutzerhandbuch — %1</translation>
    </message>
    <message>
        <source>What</source>
        <translation>Was</translation>
    </message>
    <message>
        <source>Keys</source>
        <translation>Tasten</translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>Tastenkürzel</translation>
    </message>
    <message>
        <source>PostureLab — Keyboard shortcuts</source>
        <translation>PostureLab — Tastenkürzel</translation>
    </message>
    <message>
        <source>About PostureLab</source>
        <translation>Über PostureLab</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::JobProgressDialog</name>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::MainWindow</name>
    <message>
        <source>Posture space</source>
        <translation>Haltungsraum</translation>
    </message>
    <message>
        <source>Joint torques</source>
        <translation>Gelenkdrehmomente</translation>
    </message>
    <message>
        <source>Tracking errors</source>
        <translation>Folgefehler</translation>
    </message>
    <message>
        <source>Properties</source>
        <translation>Eigenschaften</translation>
    </message>
    <message>
        <source>Stability</source>
        <translation>Stabilität</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <source>&amp;Delete</source>
        <translation>&amp;Löschen</translation>
    </message>
    <message>
        <source>Delete the selected obstacle or waypoint (Del)</source>
        <translation>Das gewählte Hindernis oder den gewählten Stützpunkt löschen (Entf)</translation>
    </message>
    <message>
        <source>D&amp;uplicate</source>
        <translation>&amp;Duplizieren</translation>
    </message>
    <message>
        <source>Duplicate the selected obstacle (Ctrl+D)</source>
        <translation>Das gewählte Hindernis duplizieren (Strg+D)</translation>
    </message>
    <message>
        <source>&amp;Compare controllers</source>
        <translation>Regler &amp;vergleichen</translation>
    </message>
    <message>
        <source>Run feedforward, PD, open loop and computed torque together (Ctrl+K)</source>
        <translation>Vorsteuerung, PD, Steuerung ohne Rückführung und Computed Torque gemeinsam laufen lassen (Strg+K)</translation>
    </message>
    <message>
        <source>&amp;Fit to scene</source>
        <translation>An Szene &amp;einpassen</translation>
    </message>
    <message>
        <source>Fit the workspace and the posture space to the scene (Ctrl+0)</source>
        <translation>Arbeitsraum und Haltungsraum an die Szene einpassen (Strg+0)</translation>
    </message>
    <message>
        <source>Fit &amp;posture views</source>
        <translation>&amp;Haltungsansichten einpassen</translation>
    </message>
    <message>
        <source>Fit the three posture-space panels to the path and the waypoints (Ctrl+Shift+F)</source>
        <translation>Die drei Haltungsraum-Felder an den Pfad und die Stützpunkte einpassen (Strg+Umschalt+F)</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>&amp;Exportieren</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Simulation</source>
        <translation>&amp;Simulation</translation>
    </message>
    <message>
        <source>&amp;Controller</source>
        <translation>&amp;Regler</translation>
    </message>
    <message>
        <source>Tools</source>
        <translation>Werkzeuge</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Rückgängig</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Wiederholen</translation>
    </message>
    <message>
        <source>More tools</source>
        <translation>Weitere Werkzeuge</translation>
    </message>
    <message>
        <source>More menus</source>
        <translation>Weitere Menüs</translation>
    </message>
    <message>
        <source>Phase plane</source>
        <translation>Phasenebene</translation>
    </message>
    <message>
        <source>Dock tabs</source>
        <translation>Dock-Reiter</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::MessageStatusBar</name>
    <message>
        <source>Message</source>
        <translation>Meldung</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::ModelExportController</name>
    <message>
        <source>Arm as &amp;MJCF (MuJoCo)…</source>
        <translation>Arm als &amp;MJCF (MuJoCo)…</translation>
    </message>
    <message>
        <source>Save the arm and its obstacles as a MuJoCo model (hinge joints, masses, inertias, damping)</source>
        <translation>Den Arm und seine Hindernisse als MuJoCo-Modell speichern (Drehgelenke, Massen, Trägheiten, Dämpfung)</translation>
    </message>
    <message>
        <source>Arm as &amp;URDF…</source>
        <translation>Arm als &amp;URDF…</translation>
    </message>
    <message>
        <source>Save the arm as a URDF robot (revolute joints, masses, inertias, damping)</source>
        <translation>Den Arm als URDF-Roboter speichern (Drehgelenke, Massen, Trägheiten, Dämpfung)</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Exportieren</translation>
    </message>
    <message>
        <source>Export the arm as MJCF</source>
        <translation>Den Arm als MJCF exportieren</translation>
    </message>
    <message>
        <source>Export the arm as URDF</source>
        <translation>Den Arm als URDF exportieren</translation>
    </message>
    <message>
        <source>MuJoCo models (*.xml)</source>
        <translation>MuJoCo-Modelle (*.xml)</translation>
    </message>
    <message>
        <source>URDF robots (*.urdf)</source>
        <translation>URDF-Roboter (*.urdf)</translation>
    </message>
    <message>
        <source>MJCF model</source>
        <translation>MJCF-Modell</translation>
    </message>
    <message>
        <source>URDF robot</source>
        <translation>URDF-Roboter</translation>
    </message>
    <message>
        <source>%1 not saved: %2</source>
        <translation>%1 nicht gespeichert: %2</translation>
    </message>
    <message>
        <source>Saved the arm as a %1 to %2</source>
        <translation>Arm als %1 nach %2 gespeichert</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::ObstacleTool</name>
    <message>
        <source>Add &amp;circle</source>
        <translation>&amp;Kreis hinzufügen</translation>
    </message>
    <message>
        <source>Add &amp;box</source>
        <translation>Re&amp;chteck hinzufügen</translation>
    </message>
    <message>
        <source>Add &amp;polygon</source>
        <translation>&amp;Polygon hinzufügen</translation>
    </message>
    <message>
        <source>Add a circular obstacle at the centre of the view</source>
        <translation>Ein kreisförmiges Hindernis in der Mitte der Ansicht hinzufügen</translation>
    </message>
    <message>
        <source>Add circle</source>
        <translation>Kreis hinzufügen</translation>
    </message>
    <message>
        <source>Add a box obstacle at the centre of the view</source>
        <translation>Ein rechteckiges Hindernis in der Mitte der Ansicht hinzufügen</translation>
    </message>
    <message>
        <source>Add box</source>
        <translation>Rechteck hinzufügen</translation>
    </message>
    <message>
        <source>Add a triangular obstacle at the centre of the view</source>
        <translation>Ein dreieckiges Hindernis in der Mitte der Ansicht hinzufügen</translation>
    </message>
    <message>
        <source>Add polygon</source>
        <translation>Polygon hinzufügen</translation>
    </message>
    <message>
        <source>Duplicate obstacle</source>
        <translation>Hindernis duplizieren</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::PathPlanningController</name>
    <message>
        <source>Plan path to the &amp;last waypoint</source>
        <translation>Pfad zum &amp;letzten Stützpunkt planen</translation>
    </message>
    <message>
        <source>Ctrl+P</source>
        <translation>Ctrl+P</translation>
    </message>
    <message>
        <source>Replace the path by a collision-free one from the first to the last waypoint</source>
        <translation>Den Pfad durch einen kollisionsfreien vom ersten zum letzten Stützpunkt ersetzen</translation>
    </message>
    <message>
        <source>Plan path to a &amp;tip…</source>
        <translation>Pfad zu einem &amp;Ziel der Spitze planen…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+P</source>
        <translation>Ctrl+Shift+P</translation>
    </message>
    <message>
        <source>Click a tip target in the workspace: the planner picks the posture (α0 and branch) that reaches it without collision</source>
        <translation>Ein Spitzenziel im Arbeitsraum anklicken: der Planer wählt die Haltung (α0 und Zweig), die es kollisionsfrei erreicht</translation>
    </message>
    <message>
        <source>Click the tip target in the workspace (Escape cancels)</source>
        <translation>Das Spitzenziel im Arbeitsraum anklicken (Esc bricht ab)</translation>
    </message>
    <message>
        <source>Plan path</source>
        <translation>Pfad planen</translation>
    </message>
    <message>
        <source>Planning a collision-free posture path…</source>
        <translation>Plane einen kollisionsfreien Haltungspfad…</translation>
    </message>
    <message>
        <source>Planned %1 waypoints in %2 ms (min clearance %3 m)</source>
        <translation>%1 Stützpunkte in %2 ms geplant (kleinster Abstand %3 m)</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::PhasePlaneDock</name>
    <message>
        <source>Phase plane</source>
        <translation>Phasenebene</translation>
    </message>
    <message>
        <source>The time-optimal timing&apos;s speed along the path against the fastest speed the motors allow at each point.</source>
        <translation>Die Geschwindigkeit der zeitoptimalen Zeitplanung entlang der Bahn gegenüber der größten Geschwindigkeit, die die Motoren an jedem Punkt zulassen.</translation>
    </message>
    <message>
        <source>No phase plane: the scene&apos;s timing is not time-optimal (Simulation ▸ Fastest timing makes it so).</source>
        <translation>Keine Phasenebene: Die Zeitplanung der Szene ist nicht zeitoptimal (Simulation ▸ Schnellster Zeitverlauf macht sie dazu).</translation>
    </message>
    <message>
        <source>No phase plane: %1</source>
        <translation>Keine Phasenebene: %1</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::PlaybackFrame</name>
    <message>
        <source>t = %1 s · %2</source>
        <translation>t = %1 s · %2</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::PlaybackPresenter</name>
    <message>
        <source>%1 %2. %3</source>
        <translation>%1 %2. %3</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::PlotExportDialog</name>
    <message>
        <source>Export plots</source>
        <translation>Diagramme exportieren</translation>
    </message>
    <message>
        <source>Joint torques</source>
        <translation>Gelenkdrehmomente</translation>
    </message>
    <message>
        <source>Tracking errors</source>
        <translation>Folgefehler</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source> dpi</source>
        <translation> dpi</translation>
    </message>
    <message>
        <source>PNG: pixels per inch (96 = screen, 300 = print). PDF, SVG: sets the page size; the drawing is vector.</source>
        <translation>PNG: Pixel pro Zoll (96 = Bildschirm, 300 = Druck). PDF, SVG: legt die Seitengröße fest; die Zeichnung ist vektoriell.</translation>
    </message>
    <message>
        <source>Whole run, axes fitted (as posturelab-cli run --plots)</source>
        <translation>Ganzer Lauf, Achsen eingepasst (wie posturelab-cli run --plots)</translation>
    </message>
    <message>
        <source>As shown (the docks&apos; zoom and playback time)</source>
        <translation>Wie angezeigt (Zoom und Wiedergabezeit der Docks)</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>Files: &lt;name&gt;-torques-&lt;controller&gt;.&lt;format&gt;, &lt;name&gt;-errors.&lt;format&gt;</source>
        <translation>Dateien: &lt;name&gt;-torques-&lt;controller&gt;.&lt;format&gt;, &lt;name&gt;-errors.&lt;format&gt;</translation>
    </message>
    <message>
        <source>Plots:</source>
        <translation>Diagramme:</translation>
    </message>
    <message>
        <source>Formats:</source>
        <translation>Formate:</translation>
    </message>
    <message>
        <source>Size:</source>
        <translation>Größe:</translation>
    </message>
    <message>
        <source>Resolution:</source>
        <translation>Auflösung:</translation>
    </message>
    <message>
        <source>Content:</source>
        <translation>Inhalt:</translation>
    </message>
    <message>
        <source>Folder:</source>
        <translation>Ordner:</translation>
    </message>
    <message>
        <source>File name:</source>
        <translation>Dateiname:</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Exportieren</translation>
    </message>
    <message>
        <source>Export plots into</source>
        <translation>Diagramme exportieren nach</translation>
    </message>
    <message>
        <source>PNG %1 × %2 pixels; PDF/SVG page %3 × %4 in</source>
        <translation>PNG %1 × %2 Pixel; PDF/SVG-Seite %3 × %4 in</translation>
    </message>
    <message>
        <source>Choose at least one plot.</source>
        <translation>Mindestens ein Diagramm wählen.</translation>
    </message>
    <message>
        <source>Choose at least one format.</source>
        <translation>Mindestens ein Format wählen.</translation>
    </message>
    <message>
        <source>Choose an existing folder.</source>
        <translation>Einen vorhandenen Ordner wählen.</translation>
    </message>
    <message>
        <source>Give a file name without &apos;/&apos;.</source>
        <translation>Einen Dateinamen ohne &apos;/&apos; angeben.</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::PlotExporter</name>
    <message>
        <source>&amp;Plots…</source>
        <translation>&amp;Diagramme…</translation>
    </message>
    <message>
        <source>Write the torque and error plots to PNG, PDF or SVG</source>
        <translation>Die Drehmoment- und Fehlerdiagramme als PNG, PDF oder SVG schreiben</translation>
    </message>
    <message>
        <source>Exporting plots…</source>
        <translation>Exportiere Diagramme…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message numerus="yes">
        <source>Exported %n plot file(s) to %1</source>
        <translation>
            <numerusform>%n Diagrammdatei nach %1 exportiert</numerusform>
            <numerusform>%n Diagrammdateien nach %1 exportiert</numerusform>
        </translation>
    </message>
    <message>
        <source>Plot export failed: %1</source>
        <translation>Diagrammexport fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Export fehlgeschlagen</translation>
    </message>
    <message>
        <source>%1 — joint torques, %2</source>
        <translation>%1 — Gelenkdrehmomente, %2</translation>
    </message>
    <message>
        <source>%1 — tracking errors</source>
        <translation>%1 — Folgefehler</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::PropertiesPresenter</name>
    <message>
        <source>&amp;Fastest timing</source>
        <translation>&amp;Schnellster Zeitverlauf</translation>
    </message>
    <message>
        <source>Time the path as fast as the motors&apos; torque and speed limits allow (Properties ▸ Arm ▸ Torque limit; Timing ▸ Torque fraction f)</source>
        <translation>Den Pfad so schnell takten, wie die Drehmoment- und Geschwindigkeitsgrenzen der Motoren erlauben (Eigenschaften ▸ Arm ▸ Drehmomentgrenze; Zeitverlauf ▸ Drehmomentanteil f)</translation>
    </message>
    <message>
        <source>Not changed: %1</source>
        <translation>Nicht geändert: %1</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::ReplayExportDialog</name>
    <message>
        <source>Export interactive replay</source>
        <translation>Interaktive Wiedergabe exportieren</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>Datei:</translation>
    </message>
    <message>
        <source>Interactive replay</source>
        <translation>Interaktive Wiedergabe</translation>
    </message>
    <message>
        <source>Web pages (*.html)</source>
        <translation>Webseiten (*.html)</translation>
    </message>
    <message>
        <source>One HTML file that opens in any browser, with nothing to download</source>
        <translation>Eine HTML-Datei, die sich in jedem Browser öffnet, ohne etwas herunterzuladen</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::RunVideo</name>
    <message>
        <source> · t = %1 s · tip error %2</source>
        <translation> · t = %1 s · Spitzenfehler %2</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::SceneFileController</name>
    <message>
        <source>&amp;New</source>
        <translation>&amp;Neu</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>Ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Speichern &amp;unter…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+S</source>
        <translation>Ctrl+Shift+S</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>Nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>Save failed</source>
        <translation>Speichern fehlgeschlagen</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>Open scene</source>
        <translation>Szene öffnen</translation>
    </message>
    <message>
        <source>PostureLab scenes (*.plab.json *.json);;All files (*)</source>
        <translation>PostureLab-Szenen (*.plab.json *.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Save scene</source>
        <translation>Szene speichern</translation>
    </message>
    <message>
        <source>PostureLab scenes (*.plab.json *.json)</source>
        <translation>PostureLab-Szenen (*.plab.json *.json)</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <source>The scene has unsaved changes. Save them first?</source>
        <translation>Die Szene hat ungespeicherte Änderungen. Zuerst speichern?</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(keine)</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <source>%1 (recovered)</source>
        <translation>%1 (wiederhergestellt)</translation>
    </message>
    <message>
        <source>%1[*] — PostureLab</source>
        <translation>%1[*] — PostureLab</translation>
    </message>
    <message>
        <source>Not opened: %1</source>
        <translation>Nicht geöffnet: %1</translation>
    </message>
    <message>
        <source>Cannot open scene</source>
        <translation>Szene kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>The scene was not opened; the current scene is unchanged.</source>
        <translation>Die Szene wurde nicht geöffnet; die aktuelle Szene ist unverändert.</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::ScenePresenter</name>
    <message>
        <source>Obstacle map: %1</source>
        <translation>Hinderniskarte: %1</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::StabilityDock</name>
    <message>
        <source>Integrator:</source>
        <translation>Integrator:</translation>
    </message>
    <message>
        <source>the scene&apos;s</source>
        <translation>der Szene</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Stability</source>
        <translation>Stabilität</translation>
    </message>
    <message>
        <source>The spectral radius of the closed loop over Kp and Kv for one integrator at the scene&apos;s dt: stable, marginal and unstable gains, the scene&apos;s gains and the largest stable ones.</source>
        <translation>Der Spektralradius des geschlossenen Regelkreises über Kp und Kv für einen Integrator beim dt der Szene: stabile, grenzstabile und instabile Verstärkungen, die Verstärkungen der Szene und die größten stabilen.</translation>
    </message>
    <message>
        <source>Stability map</source>
        <translation>Stabilitätskarte</translation>
    </message>
    <message>
        <source>Kp across, Kv up, coloured by the spectral radius; drag the circle to set the gains.</source>
        <translation>Kp nach rechts, Kv nach oben, gefärbt nach dem Spektralradius; den Kreis ziehen, um die Verstärkungen zu setzen.</translation>
    </message>
    <message>
        <source>Integrator of the stability map</source>
        <translation>Integrator der Stabilitätskarte</translation>
    </message>
    <message>
        <source>Stability map progress</source>
        <translation>Fortschritt der Stabilitätskarte</translation>
    </message>
    <message>
        <source>Use</source>
        <translation>Übernehmen</translation>
    </message>
    <message>
        <source>Use the largest stable gains</source>
        <translation>Die größten stabilen Verstärkungen übernehmen</translation>
    </message>
    <message>
        <source>Drag the circle to set Kp and Kv (one undoable edit). Rigid plant at the scene&apos;s dt, gains equal on every joint, linearized at the start of the path.</source>
        <translation>Den Kreis ziehen, um Kp und Kv zu setzen (eine rückgängig machbare Änderung). Starre Strecke beim dt der Szene, gleiche Verstärkungen an jedem Gelenk, linearisiert am Anfang des Pfads.</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Abgebrochen.</translation>
    </message>
    <message>
        <source>%1, dt = %2 s</source>
        <translation>%1, dt = %2 s</translation>
    </message>
    <message>
        <source>Largest stable gains for this dt: Kp %1, Kv %2 (ρ = %3; the edge within %4 in Kp, found by bisection)</source>
        <translation>Größte stabile Verstärkungen für dieses dt: Kp %1, Kv %2 (ρ = %3; der Rand auf %4 in Kp genau, durch Bisektion gefunden)</translation>
    </message>
    <message>
        <source>No stable gains on this map for this dt.</source>
        <translation>Keine stabilen Verstärkungen auf dieser Karte für dieses dt.</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::StatusBarPresenter</name>
    <message>
        <source>Details…</source>
        <translation>Details…</translation>
    </message>
    <message>
        <source>The whole message</source>
        <translation>Die ganze Meldung</translation>
    </message>
    <message>
        <source>Message</source>
        <translation type="vanished">Meldung</translation>
    </message>
    <message>
        <source>x = %1 m, y = %2 m</source>
        <translation>x = %1 m, y = %2 m</translation>
    </message>
    <message>
        <source>%1× real time</source>
        <translation>%1× Echtzeit</translation>
    </message>
    <message>
        <source>t = %1 / %2 s</source>
        <translation>t = %1 / %2 s</translation>
    </message>
    <message>
        <source>%1× · sim %2× real time</source>
        <translation>%1× · Sim. %2× Echtzeit</translation>
    </message>
    <message>
        <source>%1 fps</source>
        <translation>%1 fps</translation>
    </message>
    <message>
        <source>tip (%1, %2) m</source>
        <translation>Spitze (%1, %2) m</translation>
    </message>
    <message>
        <source>no contact</source>
        <translation>kein Kontakt</translation>
    </message>
    <message numerus="yes">
        <source>⚠ contact: %n link(s), %1 N</source>
        <translation>
            <numerusform>⚠ Kontakt: %n Glied, %1 N</numerusform>
            <numerusform>⚠ Kontakt: %n Glieder, %1 N</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>⚠ contact: %n link(s) overlap</source>
        <translation>
            <numerusform>⚠ Kontakt: %n Glied überlappt</numerusform>
            <numerusform>⚠ Kontakt: %n Glieder überlappen</numerusform>
        </translation>
    </message>
    <message>
        <source> · saturated %1 % of the run</source>
        <translation> · gesättigt %1 % des Laufs</translation>
    </message>
    <message>
        <source>ρ = %1 (×2 in %2)</source>
        <translation>ρ = %1 (×2 in %2)</translation>
    </message>
    <message>
        <source>ρ = %1 (%2)</source>
        <translation>ρ = %1 (%2)</translation>
    </message>
    <message>
        <source>Spectral radius of the sampled loop&apos;s one-step map at the start: below 1 stable, 1 marginal (errors neither grow nor decay), above 1 unstable</source>
        <translation>Spektralradius der Einschrittabbildung des abgetasteten Regelkreises am Anfang: unter 1 stabil, 1 grenzstabil (Fehler wachsen und schwinden nicht), über 1 instabil</translation>
    </message>
    <message>
        <source>ρ = —</source>
        <translation>ρ = —</translation>
    </message>
    <message>
        <source>%1 %2 %3</source>
        <translation>%1 %2 %3</translation>
    </message>
    <message>
        <source>Not simulated: %1</source>
        <translation>Nicht simuliert: %1</translation>
    </message>
    <message>
        <source>invalid scene</source>
        <translation>ungültige Szene</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::TipPathTool</name>
    <message>
        <source>Draw &amp;tip path</source>
        <translation>Spitzen&amp;pfad zeichnen</translation>
    </message>
    <message>
        <source>Ctrl+T</source>
        <translation>Ctrl+T</translation>
    </message>
    <message>
        <source>Click points (or drag freehand) in the workspace: the arm finds postures whose tip follows them, α0 chosen for the most room</source>
        <translation>Punkte im Arbeitsraum anklicken (oder freihand ziehen): der Arm findet Haltungen, deren Spitze ihnen folgt, α0 für den meisten Freiraum gewählt</translation>
    </message>
    <message>
        <source>Draw tip path: cancelled</source>
        <translation>Spitzenpfad zeichnen: abgebrochen</translation>
    </message>
    <message>
        <source>Click tip points in the workspace or drag freehand; drag a point to move it; Backspace removes the last, Escape leaves the tool</source>
        <translation>Spitzenpunkte im Arbeitsraum anklicken oder freihand ziehen; einen Punkt ziehen, um ihn zu verschieben; Rücktaste entfernt den letzten, Esc verlässt das Werkzeug</translation>
    </message>
    <message>
        <source>Draw tip path</source>
        <translation>Spitzenpfad zeichnen</translation>
    </message>
    <message>
        <source>Finding postures whose tip follows the drawn path…</source>
        <translation>Suche Haltungen, deren Spitze dem gezeichneten Pfad folgt…</translation>
    </message>
    <message>
        <source>Tip path: %1 points, %2 waypoints in %3 ms, min clearance %4 m, α0 %5…%6 rad</source>
        <translation>Spitzenpfad: %1 Punkte, %2 Stützpunkte in %3 ms, kleinster Abstand %4 m, α0 %5…%6 rad</translation>
    </message>
    <message>
        <source>; the branch of a1 changes %1 time(s), first on segment %2</source>
        <translation>; der Zweig von a1 wechselt %1-mal, zuerst auf Abschnitt %2</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::TraceExport</name>
    <message>
        <source>cannot create folder %1</source>
        <translation>Ordner %1 kann nicht angelegt werden</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::TraceExportDialog</name>
    <message>
        <source>Export trace as CSV</source>
        <translation>Verlauf als CSV exportieren</translation>
    </message>
    <message>
        <source>%1 (shown)</source>
        <translation>%1 (angezeigt)</translation>
    </message>
    <message>
        <source>All controllers: one file each in a folder</source>
        <translation>Alle Regler: je eine Datei in einem Ordner</translation>
    </message>
    <message>
        <source>Run:</source>
        <translation>Lauf:</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>Datei:</translation>
    </message>
    <message>
        <source>Folder for the trace files</source>
        <translation>Ordner für die Verlaufsdateien</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV-Dateien (*.csv)</translation>
    </message>
    <message>
        <source>The columns posturelab-cli run --out writes (Help ▸ User guide: Trace and summary files).</source>
        <translation>Die Spalten, die posturelab-cli run --out schreibt (Hilfe ▸ Benutzerhandbuch: Trace and summary files).</translation>
    </message>
    <message>
        <source>Folder:</source>
        <translation>Ordner:</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::VideoExportDialog</name>
    <message>
        <source>Export video</source>
        <translation>Video exportieren</translation>
    </message>
    <message>
        <source>Frame size:</source>
        <translation>Bildgröße:</translation>
    </message>
    <message>
        <source> fps</source>
        <translation> fps</translation>
    </message>
    <message>
        <source>Frame rate:</source>
        <translation>Bildrate:</translation>
    </message>
    <message>
        <source> × real time</source>
        <translation> × Echtzeit</translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation>Geschwindigkeit:</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>Datei:</translation>
    </message>
    <message>
        <source>Video file</source>
        <translation>Videodatei</translation>
    </message>
    <message>
        <source>Videos (*.mp4 *.webm *.gif)</source>
        <translation>Videos (*.mp4 *.webm *.gif)</translation>
    </message>
    <message>
        <source>.mp4 (H.264), .webm (VP9) or .gif; every run shown is drawn, side by side</source>
        <translation>.mp4 (H.264), .webm (VP9) oder .gif; jeder angezeigte Lauf wird gezeichnet, nebeneinander</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::ViewExportController</name>
    <message>
        <source>&amp;Workspace image…</source>
        <translation>&amp;Arbeitsraumbild…</translation>
    </message>
    <message>
        <source>Save the workspace as shown (without selection handles) as PNG or SVG</source>
        <translation>Den Arbeitsraum wie angezeigt (ohne Auswahl-Anfasser) als PNG oder SVG speichern</translation>
    </message>
    <message>
        <source>&amp;Trace as CSV…</source>
        <translation>&amp;Verlauf als CSV…</translation>
    </message>
    <message>
        <source>Save the run&apos;s trace with the columns of posturelab-cli run --out</source>
        <translation>Den Verlauf des Laufs mit den Spalten von posturelab-cli run --out speichern</translation>
    </message>
    <message>
        <source>&amp;Animation…</source>
        <translation>A&amp;nimation…</translation>
    </message>
    <message>
        <source>Save the run as numbered PNG frames, optionally a GIF</source>
        <translation>Den Lauf als nummerierte PNG-Bilder speichern, wahlweise als GIF</translation>
    </message>
    <message>
        <source>&amp;Video…</source>
        <translation>V&amp;ideo…</translation>
    </message>
    <message>
        <source>Save the runs shown as a video (.mp4, .webm) or a GIF, with a caption</source>
        <translation>Die angezeigten Läufe als Video (.mp4, .webm) oder GIF speichern, mit Beschriftung</translation>
    </message>
    <message>
        <source>&amp;Interactive replay…</source>
        <translation>Interaktive &amp;Wiedergabe…</translation>
    </message>
    <message>
        <source>Save the runs shown as one HTML file to scrub through in any browser</source>
        <translation>Die angezeigten Läufe als eine HTML-Datei speichern, in jedem Browser durchspulbar</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Exportieren</translation>
    </message>
    <message>
        <source>Workspace image not saved: %1</source>
        <translation>Arbeitsraumbild nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>Saved the workspace to %1</source>
        <translation>Arbeitsraum nach %1 gespeichert</translation>
    </message>
    <message>
        <source>Trace not saved: there is no simulated run</source>
        <translation>Verlauf nicht gespeichert: es gibt keinen simulierten Lauf</translation>
    </message>
    <message>
        <source>Trace not saved: there is no such run</source>
        <translation>Verlauf nicht gespeichert: diesen Lauf gibt es nicht</translation>
    </message>
    <message>
        <source>Traces not saved: %1</source>
        <translation>Verläufe nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>Saved %1 traces to %2</source>
        <translation>%1 Verläufe nach %2 gespeichert</translation>
    </message>
    <message>
        <source>Trace not saved: %1</source>
        <translation>Verlauf nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>Saved the trace to %1</source>
        <translation>Verlauf nach %1 gespeichert</translation>
    </message>
    <message>
        <source>Animation not saved: there is no simulated run</source>
        <translation>Animation nicht gespeichert: es gibt keinen simulierten Lauf</translation>
    </message>
    <message>
        <source>Animation not started: another one is being exported</source>
        <translation>Animation nicht gestartet: eine andere wird gerade exportiert</translation>
    </message>
    <message>
        <source>Export animation</source>
        <translation>Animation exportieren</translation>
    </message>
    <message>
        <source>%1 already holds %2 frame-*.png files. Replace them?</source>
        <translation>%1 enthält bereits %2 frame-*.png-Dateien. Ersetzen?</translation>
    </message>
    <message>
        <source>Animation not exported: the frames in %1 were kept</source>
        <translation>Animation nicht exportiert: die Bilder in %1 wurden behalten</translation>
    </message>
    <message>
        <source>Animation not exported: %1</source>
        <translation>Animation nicht exportiert: %1</translation>
    </message>
    <message>
        <source>Frame 0 of %1</source>
        <translation>Bild 0 von %1</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Frame %1 of %2</source>
        <translation>Bild %1 von %2</translation>
    </message>
    <message>
        <source>Closing animation.gif…</source>
        <translation>Schließe animation.gif…</translation>
    </message>
    <message>
        <source>Animation cancelled: %1 of %2 frames written to %3</source>
        <translation>Animation abgebrochen: %1 von %2 Bildern nach %3 geschrieben</translation>
    </message>
    <message>
        <source>Animation stopped after %1 of %2 frames: %3</source>
        <translation>Animation nach %1 von %2 Bildern angehalten: %3</translation>
    </message>
    <message>
        <source>Wrote %1 frames%2 to %3 in %4 s</source>
        <translation>%1 Bilder%2 in %4 s nach %3 geschrieben</translation>
    </message>
    <message>
        <source> and animation.gif</source>
        <translation> und animation.gif</translation>
    </message>
    <message>
        <source>Video not saved: there is no simulated run</source>
        <translation>Video nicht gespeichert: es gibt keinen simulierten Lauf</translation>
    </message>
    <message>
        <source>Video not saved: %1 is not .mp4, .webm or .gif</source>
        <translation>Video nicht gespeichert: %1 ist weder .mp4, .webm noch .gif</translation>
    </message>
    <message>
        <source>Video not saved: %1</source>
        <translation>Video nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>Export video</source>
        <translation>Video exportieren</translation>
    </message>
    <message>
        <source>Video not started: another export is running</source>
        <translation>Video nicht gestartet: ein anderer Export läuft</translation>
    </message>
    <message>
        <source>Video cancelled: nothing was written</source>
        <translation>Video abgebrochen: nichts wurde geschrieben</translation>
    </message>
    <message>
        <source>Saved the video to %1</source>
        <translation>Video nach %1 gespeichert</translation>
    </message>
    <message>
        <source>Replay not saved: there is no simulated run</source>
        <translation>Wiedergabe nicht gespeichert: es gibt keinen simulierten Lauf</translation>
    </message>
    <message>
        <source>Export interactive replay</source>
        <translation>Interaktive Wiedergabe exportieren</translation>
    </message>
    <message>
        <source>Replay not started: another export is running</source>
        <translation>Wiedergabe nicht gestartet: ein anderer Export läuft</translation>
    </message>
    <message>
        <source>Replay not saved: %1</source>
        <translation>Wiedergabe nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>Saved the interactive replay to %1</source>
        <translation>Interaktive Wiedergabe nach %1 gespeichert</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::WaypointTipTool</name>
    <message>
        <source>[%1, %2] rad</source>
        <translation>[%1, %2] rad</translation>
    </message>
    <message>
        <source>α0 = %1 is outside the reachable %2: held at %3</source>
        <translation>α0 = %1 liegt außerhalb des erreichbaren %2: bei %3 gehalten</translation>
    </message>
    <message>
        <source>Shift-drag: α0 = %1 rad follows the pointer&apos;s turn about the base, the tip stays; reachable %2</source>
        <translation>Umschalt-Ziehen: α0 = %1 rad folgt der Drehung des Zeigers um die Basis, die Spitze bleibt; erreichbar %2</translation>
    </message>
    <message>
        <source>out of reach</source>
        <translation>außer Reichweite</translation>
    </message>
    <message>
        <source>Shift held: drag the tip around the base to turn α0 with the pointer; the tip stays</source>
        <translation>Umschalt gedrückt: die Spitze um die Basis ziehen, um α0 mit dem Zeiger zu drehen; die Spitze bleibt</translation>
    </message>
    <message>
        <source>Drag the tip to move it (α0 held); hold Shift and drag around the base to turn α0</source>
        <translation>Die Spitze ziehen, um sie zu bewegen (α0 bleibt); mit gedrückter Umschalttaste um die Basis ziehen, um α0 zu drehen</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::WaypointTool</name>
    <message>
        <source>A path needs at least two waypoints</source>
        <translation>Ein Pfad braucht mindestens zwei Stützpunkte</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::WorkspaceExportDialog</name>
    <message>
        <source>Export workspace image</source>
        <translation>Arbeitsraumbild exportieren</translation>
    </message>
    <message>
        <source>PNG image</source>
        <translation>PNG-Bild</translation>
    </message>
    <message>
        <source>SVG drawing</source>
        <translation>SVG-Zeichnung</translation>
    </message>
    <message>
        <source>Format:</source>
        <translation>Format:</translation>
    </message>
    <message>
        <source>Size:</source>
        <translation>Größe:</translation>
    </message>
    <message>
        <source>PNG pixels and DPI per logical pixel: 2 × gives a sharper image of the same physical size</source>
        <translation>PNG-Pixel und DPI je logischem Pixel: 2 × ergibt ein schärferes Bild derselben physischen Größe</translation>
    </message>
    <message>
        <source>Scale (PNG):</source>
        <translation>Skalierung (PNG):</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>Datei:</translation>
    </message>
    <message>
        <source>SVG drawings (*.svg)</source>
        <translation>SVG-Zeichnungen (*.svg)</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG-Bilder (*.png)</translation>
    </message>
</context>
<context>
    <name>posturelab::gui::WorkspaceImageExport</name>
    <message>
        <source>cannot write %1: %2</source>
        <translation>%1 kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>PNG encoding failed</source>
        <translation>PNG-Kodierung fehlgeschlagen</translation>
    </message>
    <message>
        <source>image size %1 × %2 px: each side must be 1 … %3</source>
        <translation>Bildgröße %1 × %2 px: jede Seite muss 1 … %3 sein</translation>
    </message>
    <message>
        <source>scale %1: must be %2 … %3</source>
        <translation>Skalierung %1: muss %2 … %3 sein</translation>
    </message>
    <message>
        <source>PostureLab workspace</source>
        <translation>PostureLab-Arbeitsraum</translation>
    </message>
    <message>
        <source>SVG generator did not start</source>
        <translation>SVG-Generator ist nicht gestartet</translation>
    </message>
</context>
<context>
    <name>posturelab::widgets::ErrorGrowth</name>
    <message>
        <source>never</source>
        <translation>nie</translation>
    </message>
    <message>
        <source>years</source>
        <translation>Jahren</translation>
    </message>
    <message>
        <source>days</source>
        <translation>Tagen</translation>
    </message>
    <message>
        <source>h</source>
        <translation>h</translation>
    </message>
    <message>
        <source>min</source>
        <translation>min</translation>
    </message>
    <message>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <source>ms</source>
        <translation>ms</translation>
    </message>
</context>
<context>
    <name>posturelab::widgets::ErrorPlot</name>
    <message>
        <source>Compare controllers</source>
        <translation>Regler vergleichen</translation>
    </message>
    <message>
        <source>Show feedforward, PD, open loop and computed torque together</source>
        <translation>Vorsteuerung, PD, Steuerung ohne Rückführung und Computed Torque gemeinsam zeigen</translation>
    </message>
    <message>
        <source>Log scale</source>
        <translation>Log. Skala</translation>
    </message>
    <message>
        <source>Tracking errors</source>
        <translation>Folgefehler</translation>
    </message>
    <message>
        <source>Posture error and tip error over time, one line per controller, up to the playback time.</source>
        <translation>Haltungsfehler und Spitzenfehler über der Zeit, eine Linie je Regler, bis zur Wiedergabezeit.</translation>
    </message>
    <message>
        <source>Tracking error plot</source>
        <translation>Folgefehlerdiagramm</translation>
    </message>
    <message>
        <source>Posture error in radians and tip error in metres against time in seconds; hover for values, wheel to zoom, double-click to fit.</source>
        <translation>Haltungsfehler in Radiant und Spitzenfehler in Metern über der Zeit in Sekunden; Zeiger darüber für Werte, Mausrad zum Zoomen, Doppelklick zum Einpassen.</translation>
    </message>
    <message>
        <source>posture error [rad]</source>
        <translation>Haltungsfehler [rad]</translation>
    </message>
    <message>
        <source>tip error [m]</source>
        <translation>Spitzenfehler [m]</translation>
    </message>
    <message>
        <source>t [s]</source>
        <translation>t [s]</translation>
    </message>
    <message>
        <source>tip error</source>
        <translation>Spitzenfehler</translation>
    </message>
    <message>
        <source>posture error</source>
        <translation>Haltungsfehler</translation>
    </message>
</context>
<context>
    <name>posturelab::widgets::PhasePlanePlot</name>
    <message>
        <source>Phase plane</source>
        <translation>Phasenebene</translation>
    </message>
    <message>
        <source>The time-optimal time scaling ż(z) under the boundary of what the motors allow.</source>
        <translation>Die zeitoptimale Zeitskalierung ż(z) unter der Grenze dessen, was die Motoren zulassen.</translation>
    </message>
    <message>
        <source>z (path parameter)</source>
        <translation>z (Bahnparameter)</translation>
    </message>
    <message>
        <source>ż [1/s]</source>
        <translation>ż [1/s]</translation>
    </message>
    <message>
        <source>time-optimal ż(z)</source>
        <translation>zeitoptimales ż(z)</translation>
    </message>
    <message>
        <source>maximum-velocity curve</source>
        <translation>Höchstgeschwindigkeitskurve</translation>
    </message>
    <message>
        <source>controllable bound</source>
        <translation>steuerbare Grenze</translation>
    </message>
    <message>
        <source>T = %1 s on %2 grid intervals; peak ż = %3 1/s. The profile rides the boundary where a limit binds.</source>
        <translation>T = %1 s auf %2 Gitterintervallen; größtes ż = %3 1/s. Das Profil läuft auf der Grenze, wo eine Beschränkung greift.</translation>
    </message>
</context>
<context>
    <name>posturelab::widgets::PostureSpaceView</name>
    <message>
        <source>Posture space</source>
        <translation>Haltungsraum</translation>
    </message>
    <message>
        <source>Three linked projections of the posture space (a1, a2, alpha0) with the path, the waypoints, the desired and actual posture and the obstacle map of one alpha0 slice.</source>
        <translation>Drei verknüpfte Projektionen des Haltungsraums (a1, a2, alpha0) mit dem Pfad, den Stützpunkten, der Soll- und Ist-Haltung und der Hinderniskarte eines alpha0-Schnitts.</translation>
    </message>
    <message>
        <source>Posture space panels</source>
        <translation>Haltungsraum-Felder</translation>
    </message>
    <message>
        <source>Drag a waypoint marker to move it, double-click to insert one, Delete removes the selected one, F fits the view.</source>
        <translation>Eine Stützpunktmarke ziehen, um sie zu verschieben, Doppelklick fügt eine ein, Entf entfernt die gewählte, F passt die Ansicht ein.</translation>
    </message>
    <message>
        <source>path η(z)</source>
        <translation>Pfad η(z)</translation>
    </message>
    <message>
        <source>waypoints</source>
        <translation>Stützpunkte</translation>
    </message>
    <message>
        <source>selected</source>
        <translation>gewählt</translation>
    </message>
    <message>
        <source>desired λ_d(t)</source>
        <translation>Soll λ_d(t)</translation>
    </message>
    <message>
        <source>actual λ(t)</source>
        <translation>Ist λ(t)</translation>
    </message>
    <message>
        <source>free</source>
        <translation>frei</translation>
    </message>
    <message>
        <source>obstacle</source>
        <translation>Hindernis</translation>
    </message>
    <message>
        <source>self-intersecting</source>
        <translation>selbstüberschneidend</translation>
    </message>
    <message>
        <source>obstacle map at α₀ = %1 rad</source>
        <translation>Hinderniskarte bei α₀ = %1 rad</translation>
    </message>
    <message>
        <source>Move earlier</source>
        <translation>Nach vorn</translation>
    </message>
    <message>
        <source>Move later</source>
        <translation>Nach hinten</translation>
    </message>
    <message>
        <source>Delete waypoint</source>
        <translation>Stützpunkt löschen</translation>
    </message>
    <message>
        <source>Insert waypoint here</source>
        <translation>Stützpunkt hier einfügen</translation>
    </message>
    <message>
        <source>Fit view</source>
        <translation>Ansicht einpassen</translation>
    </message>
</context>
<context>
    <name>posturelab::widgets::PropertiesPanel</name>
    <message>
        <source>Properties</source>
        <translation>Eigenschaften</translation>
    </message>
    <message>
        <source>The scene&apos;s controller, timing, simulation and arm, and the selected obstacle or waypoint; every edit is undoable and re-runs the simulation.</source>
        <translation>Regler, Zeitverlauf, Simulation und Arm der Szene sowie das gewählte Hindernis oder der gewählte Stützpunkt; jede Änderung ist rückgängig machbar und startet die Simulation neu.</translation>
    </message>
    <message>
        <source>Scroll the properties vertically</source>
        <translation>Die Eigenschaften senkrecht rollen</translation>
    </message>
    <message>
        <source>Scroll the properties horizontally</source>
        <translation>Die Eigenschaften waagrecht rollen</translation>
    </message>
    <message>
        <source>Controller</source>
        <translation>Regler</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>Typ</translation>
    </message>
    <message>
        <source>Feedforward (τ_ff + PD)</source>
        <translation>Vorsteuerung (τ_ff + PD)</translation>
    </message>
    <message>
        <source>PD only</source>
        <translation>Nur PD</translation>
    </message>
    <message>
        <source>Open loop (τ_ff)</source>
        <translation>Ohne Rückführung (τ_ff)</translation>
    </message>
    <message>
        <source>Computed torque</source>
        <translation>Computed Torque</translation>
    </message>
    <message>
        <source>Kp</source>
        <translation>Kp</translation>
    </message>
    <message>
        <source> N·m/rad</source>
        <translation> N·m/rad</translation>
    </message>
    <message>
        <source>Kv</source>
        <translation>Kv</translation>
    </message>
    <message>
        <source> N·m·s/rad</source>
        <translation> N·m·s/rad</translation>
    </message>
    <message>
        <source>Spectral radius ρ of the linearized closed loop&apos;s one-step matrix at the start posture; ρ &gt; 1 means the run will diverge</source>
        <translation>Spektralradius ρ der Einschrittmatrix des linearisierten geschlossenen Regelkreises in der Starthaltung; ρ &gt; 1 heißt, der Lauf divergiert</translation>
    </message>
    <message>
        <source>Stability ρ</source>
        <translation>Stabilität ρ</translation>
    </message>
    <message>
        <source>Timing</source>
        <translation>Zeitverlauf</translation>
    </message>
    <message>
        <source>Profile</source>
        <translation>Profil</translation>
    </message>
    <message>
        <source>Duration T</source>
        <translation>Dauer T</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Torque fraction f</source>
        <translation>Drehmomentanteil f</translation>
    </message>
    <message>
        <source>Time-optimal: the share of the torque limit the feedforward torque may use; the rest is left for feedback</source>
        <translation>Zeitoptimal: der Anteil der Drehmomentgrenze, den das Vorsteuerungsmoment nutzen darf; der Rest bleibt für die Rückführung</translation>
    </message>
    <message>
        <source>Path</source>
        <translation>Pfad</translation>
    </message>
    <message>
        <source>Simulation</source>
        <translation>Simulation</translation>
    </message>
    <message>
        <source>Step dt</source>
        <translation>Zeitschritt dt</translation>
    </message>
    <message>
        <source>Integrator</source>
        <translation>Integrator</translation>
    </message>
    <message>
        <source>Plant</source>
        <translation>Strecke</translation>
    </message>
    <message>
        <source>Rigid body (exact)</source>
        <translation>Starrkörper (exakt)</translation>
    </message>
    <message>
        <source>Box2D</source>
        <translation>Box2D</translation>
    </message>
    <message>
        <source>Arm</source>
        <translation>Arm</translation>
    </message>
    <message>
        <source>Links n</source>
        <translation>Glieder n</translation>
    </message>
    <message>
        <source>Link length L</source>
        <translation>Gliedlänge L</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>Link mass m</source>
        <translation>Gliedmasse m</translation>
    </message>
    <message>
        <source> kg</source>
        <translation> kg</translation>
    </message>
    <message>
        <source>Gravity g</source>
        <translation>Schwerkraft g</translation>
    </message>
    <message>
        <source> m/s²</source>
        <translation> m/s²</translation>
    </message>
    <message>
        <source>Torque limit</source>
        <translation>Drehmomentgrenze</translation>
    </message>
    <message>
        <source> N·m</source>
        <translation> N·m</translation>
    </message>
    <message>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <source>Speed limit</source>
        <translation>Geschwindigkeitsgrenze</translation>
    </message>
    <message>
        <source> rad/s</source>
        <translation> rad/s</translation>
    </message>
    <message>
        <source>Obstacle</source>
        <translation>Hindernis</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Centre x</source>
        <translation>Mitte x</translation>
    </message>
    <message>
        <source>Centre y</source>
        <translation>Mitte y</translation>
    </message>
    <message>
        <source>Radius</source>
        <translation>Radius</translation>
    </message>
    <message>
        <source>Width</source>
        <translation>Breite</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>Höhe</translation>
    </message>
    <message>
        <source>Angle</source>
        <translation>Winkel</translation>
    </message>
    <message>
        <source>Waypoint</source>
        <translation>Stützpunkt</translation>
    </message>
    <message>
        <source> rad</source>
        <translation> rad</translation>
    </message>
    <message>
        <source>per-joint gains in the scene file: joint 1 shown</source>
        <translation>Verstärkungen je Gelenk in der Szenendatei: Gelenk 1 angezeigt</translation>
    </message>
    <message>
        <source> 1/s²</source>
        <translation> 1/s²</translation>
    </message>
    <message>
        <source> 1/s</source>
        <translation> 1/s</translation>
    </message>
    <message>
        <source>ρ = %1 — stable</source>
        <translation>ρ = %1 — stabil</translation>
    </message>
    <message>
        <source>ρ = %1 — marginal: errors neither grow nor decay</source>
        <translation>ρ = %1 — grenzstabil: Fehler wachsen und schwinden nicht</translation>
    </message>
    <message>
        <source>ρ = %1 — unstable: errors double in %2 of simulated time</source>
        <translation>ρ = %1 — instabil: Fehler verdoppeln sich in %2 simulierter Zeit</translation>
    </message>
    <message>
        <source>Obstacle %1</source>
        <translation>Hindernis %1</translation>
    </message>
    <message>
        <source>circle</source>
        <translation>Kreis</translation>
    </message>
    <message>
        <source>box</source>
        <translation>Rechteck</translation>
    </message>
    <message>
        <source>polygon, %1 vertices</source>
        <translation>Polygon, %1 Ecken</translation>
    </message>
    <message>
        <source>Waypoint %1</source>
        <translation>Stützpunkt %1</translation>
    </message>
    <message>
        <source>Show and set the motors&apos; limits of every joint at once, or of one joint</source>
        <translation>Die Grenzen der Motoren aller Gelenke auf einmal oder eines einzelnen Gelenks zeigen und setzen</translation>
    </message>
    <message>
        <source>All joints</source>
        <translation>Alle Gelenke</translation>
    </message>
    <message>
        <source>Joint %1</source>
        <translation>Gelenk %1</translation>
    </message>
    <message>
        <source>Joint %1&apos;s limit; the other joints keep theirs</source>
        <translation>Grenze von Gelenk %1; die anderen Gelenke behalten ihre</translation>
    </message>
    <message>
        <source>The joints&apos; limits differ: joint 1&apos;s shown; a value here sets every joint</source>
        <translation>Die Grenzen der Gelenke unterscheiden sich: gezeigt wird die von Gelenk 1; ein Wert hier setzt alle Gelenke</translation>
    </message>
    <message>
        <source>No torque limit: choose All joints and set one for every joint first</source>
        <translation>Keine Drehmomentgrenze: zuerst „Alle Gelenke“ wählen und eine für alle Gelenke setzen</translation>
    </message>
    <message>
        <source>No speed limit: choose All joints and set one for every joint first</source>
        <translation>Keine Geschwindigkeitsgrenze: zuerst „Alle Gelenke“ wählen und eine für alle Gelenke setzen</translation>
    </message>
</context>
<context>
    <name>posturelab::widgets::StabilityMapPlot</name>
    <message>
        <source>scene gains</source>
        <translation>Verstärkungen der Szene</translation>
    </message>
    <message>
        <source>Kp</source>
        <translation>Kp</translation>
    </message>
    <message>
        <source>Kv</source>
        <translation>Kv</translation>
    </message>
    <message>
        <source>spectral radius</source>
        <translation>Spektralradius</translation>
    </message>
    <message>
        <source>ρ − 1: stable (−) · marginal (0) · unstable (+)</source>
        <translation type="vanished">ρ − 1: stabil (−) · grenzstabil (0) · instabil (+)</translation>
    </message>
    <message>
        <source>ρ = 1</source>
        <translation>ρ = 1</translation>
    </message>
    <message>
        <source>largest stable gains</source>
        <translation>größte stabile Verstärkungen</translation>
    </message>
    <message>
        <source>ρ − 1 (− stable, + unstable)</source>
        <translation>ρ − 1 (− stabil, + instabil)</translation>
    </message>
</context>
<context>
    <name>posturelab::widgets::TorquePlot</name>
    <message>
        <source>Joint whose torques are shown</source>
        <translation>Gelenk, dessen Drehmomente angezeigt werden</translation>
    </message>
    <message>
        <source>all joints</source>
        <translation>alle Gelenke</translation>
    </message>
    <message>
        <source>Joint torques</source>
        <translation>Gelenkdrehmomente</translation>
    </message>
    <message>
        <source>Feedforward (dashed) and applied (solid) torque of every joint over time, up to the playback time.</source>
        <translation>Vorsteuerungsmoment (gestrichelt) und aufgebrachtes Drehmoment (durchgezogen) jedes Gelenks über der Zeit, bis zur Wiedergabezeit.</translation>
    </message>
    <message>
        <source>Joint torque plot</source>
        <translation>Gelenkdrehmoment-Diagramm</translation>
    </message>
    <message>
        <source>Torque in newton metres against time in seconds; hover for values, wheel to zoom, double-click to fit.</source>
        <translation>Drehmoment in Newtonmetern über der Zeit in Sekunden; Zeiger darüber für Werte, Mausrad zum Zoomen, Doppelklick zum Einpassen.</translation>
    </message>
    <message>
        <source>Joint shown</source>
        <translation>Angezeigtes Gelenk</translation>
    </message>
    <message>
        <source>t [s]</source>
        <translation>t [s]</translation>
    </message>
    <message>
        <source>τ [N·m]</source>
        <translation>τ [N·m]</translation>
    </message>
    <message>
        <source>Show:</source>
        <translation>Zeigen:</translation>
    </message>
    <message>
        <source>τ_ff joint %1</source>
        <translation>τ_ff Gelenk %1</translation>
    </message>
    <message>
        <source>joint %1, τ_ff</source>
        <translation>Gelenk %1, τ_ff</translation>
    </message>
    <message>
        <source>τ joint %1</source>
        <translation>τ Gelenk %1</translation>
    </message>
    <message>
        <source>joint %1, τ</source>
        <translation>Gelenk %1, τ</translation>
    </message>
    <message>
        <source>all joints (heat map)</source>
        <translation>alle Gelenke (Heatmap)</translation>
    </message>
    <message>
        <source>joint</source>
        <translation>Gelenk</translation>
    </message>
    <message>
        <source>joint %1</source>
        <translation>Gelenk %1</translation>
    </message>
    <message>
        <source>τ_ff (nominal)</source>
        <translation>τ_ff (nominal)</translation>
    </message>
    <message>
        <source>τ (applied)</source>
        <translation>τ (aufgebracht)</translation>
    </message>
    <message>
        <source>applied τ of joints 1–%1 over time
(pick a joint for its curves)</source>
        <translation>aufgebrachtes τ der Gelenke 1–%1 über der Zeit
(ein Gelenk wählen für seine Kurven)</translation>
    </message>
    <message>
        <source>colours: joints 1–%1
dashed: τ_ff (nominal) · solid: τ (applied)</source>
        <translation>Farben: Gelenke 1–%1
gestrichelt: τ_ff (nominal) · durchgezogen: τ (aufgebracht)</translation>
    </message>
    <message>
        <source>dashed: τ_ff (nominal)
solid: τ (applied)</source>
        <translation>gestrichelt: τ_ff (nominal)
durchgezogen: τ (aufgebracht)</translation>
    </message>
    <message>
        <source>±limit</source>
        <translation>±Grenze</translation>
    </message>
    <message>
        <source>±f·limit (τ_ff)</source>
        <translation>±f·Grenze (τ_ff)</translation>
    </message>
    <message>
        <source>saturated</source>
        <translation>gesättigt</translation>
    </message>
</context>
<context>
    <name>posturelab::widgets::TransportBar</name>
    <message>
        <source>Playback</source>
        <translation>Wiedergabe</translation>
    </message>
    <message>
        <source>Play, step and seek through the simulated run; the time and the playback speed.</source>
        <translation>Den simulierten Lauf abspielen, schrittweise durchgehen und darin springen; die Zeit und die Wiedergabegeschwindigkeit.</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>Abspielen</translation>
    </message>
    <message>
        <source>Step back</source>
        <translation>Schritt zurück</translation>
    </message>
    <message>
        <source>Step forward</source>
        <translation>Schritt vor</translation>
    </message>
    <message>
        <source>Reset to t = 0</source>
        <translation>Auf t = 0 zurücksetzen</translation>
    </message>
    <message>
        <source>Jump to the end</source>
        <translation>Zum Ende springen</translation>
    </message>
    <message>
        <source>Timeline: click or drag to seek</source>
        <translation>Zeitleiste: klicken oder ziehen zum Springen</translation>
    </message>
    <message>
        <source>Timeline</source>
        <translation>Zeitleiste</translation>
    </message>
    <message>
        <source>Playback time; click or drag to seek, Home and End jump</source>
        <translation>Wiedergabezeit; klicken oder ziehen zum Springen, Pos1 und Ende springen</translation>
    </message>
    <message>
        <source>Playback speed</source>
        <translation>Wiedergabegeschwindigkeit</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
</context>
<context>
    <name>posturelab::widgets::WorkspaceView</name>
    <message>
        <source>arm</source>
        <translation>Arm</translation>
    </message>
    <message>
        <source>desired</source>
        <translation>Soll</translation>
    </message>
    <message>
        <source>waypoint</source>
        <translation>Stützpunkt</translation>
    </message>
    <message>
        <source>serpenoid curve</source>
        <translation>Serpenoid-Kurve</translation>
    </message>
    <message>
        <source>desired tip</source>
        <translation>Soll-Spitze</translation>
    </message>
    <message>
        <source>actual tip</source>
        <translation>Ist-Spitze</translation>
    </message>
    <message>
        <source>drawn tip path</source>
        <translation>gezeichneter Spitzenpfad</translation>
    </message>
    <message>
        <source>contact</source>
        <translation>Kontakt</translation>
    </message>
    <message>
        <source>normal force (10 px = %1 N)</source>
        <translation>Normalkraft (10 px = %1 N)</translation>
    </message>
    <message>
        <source>overlap (no contact force)</source>
        <translation>Überlappung (keine Kontaktkraft)</translation>
    </message>
    <message>
        <source>waypoint %1</source>
        <translation>Stützpunkt %1</translation>
    </message>
    <message>
        <source>[m]</source>
        <translation>[m]</translation>
    </message>
    <message>
        <source>Workspace</source>
        <translation>Arbeitsraum</translation>
    </message>
    <message>
        <source>The arm, its desired ghost, the serpenoid curve, the tip trails and the obstacles in metres. Drag obstacles and their handles, drag a waypoint&apos;s tip, wheel to zoom, right-drag to pan.</source>
        <translation>Der Arm, sein Soll-Schatten, die Serpenoid-Kurve, die Spitzenspuren und die Hindernisse in Metern. Hindernisse und ihre Anfasser ziehen, die Spitze eines Stützpunkts ziehen, Mausrad zum Zoomen, mit rechter Maustaste ziehen zum Verschieben.</translation>
    </message>
    <message>
        <source>out of reach</source>
        <translation>außer Reichweite</translation>
    </message>
</context>
</TS>
