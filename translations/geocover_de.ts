<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>BackgroundTask</name>
    <message>
        <source>out of memory while %1</source>
        <translation>Kein Speicher mehr beim %1</translation>
    </message>
    <message>
        <source>unknown error while %1</source>
        <translation>Unbekannter Fehler beim %1</translation>
    </message>
    <message>
        <source>failed while %1</source>
        <translation>Fehlgeschlagen beim %1</translation>
    </message>
</context>
<context>
    <name>GuiOptions</name>
    <message>
        <source>GeoCover: camera viewpoints and robot paths for NDT inspection.</source>
        <translation>GeoCover: Kamerablickpunkte und Roboterbahnen für die zerstörungsfreie Prüfung (ZfP).</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <source>GeoCover projects (*.cppproj)</source>
        <translation>GeoCover-Projekte (*.cppproj)</translation>
    </message>
    <message>
        <source>%1 is running: export when it is done</source>
        <translation>%1 läuft: exportieren Sie, wenn es fertig ist</translation>
    </message>
    <message>
        <source>Simulating the robot program</source>
        <translation>Roboterprogramm wird simuliert</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation>&amp;Neu</translation>
    </message>
    <message>
        <source>Start an empty project</source>
        <translation>Ein leeres Projekt beginnen</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>Ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>Open a project or a panel file</source>
        <translation>Ein Projekt oder eine Bauteildatei öffnen</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>Zu&amp;letzt geöffnet</translation>
    </message>
    <message>
        <source>&amp;Import Panel</source>
        <translation>Bauteil &amp;importieren</translation>
    </message>
    <message>
        <source>All Supported Formats…</source>
        <translation>Alle unterstützten Formate…</translation>
    </message>
    <message>
        <source>Import a panel mesh or CAD file (STL, OBJ, PLY, STEP…)</source>
        <translation>Ein Bauteilnetz oder eine CAD-Datei importieren (STL, OBJ, PLY, STEP…)</translation>
    </message>
    <message>
        <source>Import Sa&amp;mple Panel</source>
        <translation>Beis&amp;pielbauteil importieren</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <source>Save the project</source>
        <translation>Das Projekt speichern</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Speichern &amp;unter…</translation>
    </message>
    <message>
        <source>Save the project under a new name</source>
        <translation>Das Projekt unter einem neuen Namen speichern</translation>
    </message>
    <message>
        <source>&amp;Export Program…</source>
        <translation>Programm e&amp;xportieren…</translation>
    </message>
    <message>
        <source>Write the robot or machine program of the travel path</source>
        <translation>Das Roboter- oder Maschinenprogramm des Verfahrwegs schreiben</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>Quit GeoCover</source>
        <translation>GeoCover beenden</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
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
        <source>&amp;Preferences…</source>
        <translation>&amp;Einstellungen…</translation>
    </message>
    <message>
        <source>Language, autosave and preview settings</source>
        <translation>Einstellungen für Sprache, automatisches Speichern und Vorschau</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Docks</source>
        <translation>An&amp;dockfenster</translation>
    </message>
    <message>
        <source>&amp;Front</source>
        <translation>&amp;Vorne</translation>
    </message>
    <message>
        <source>Look along +Y</source>
        <translation>Blick entlang +Y</translation>
    </message>
    <message>
        <source>&amp;Top</source>
        <translation>&amp;Oben</translation>
    </message>
    <message>
        <source>Look down −Z</source>
        <translation>Blick nach unten entlang −Z</translation>
    </message>
    <message>
        <source>&amp;Side</source>
        <translation>&amp;Seite</translation>
    </message>
    <message>
        <source>Look along −X</source>
        <translation>Blick entlang −X</translation>
    </message>
    <message>
        <source>&amp;Isometric</source>
        <translation>&amp;Isometrisch</translation>
    </message>
    <message>
        <source>Look from +X, −Y, +Z</source>
        <translation>Blick aus Richtung +X, −Y, +Z</translation>
    </message>
    <message>
        <source>Fit to &amp;Panel</source>
        <translation>An &amp;Bauteil anpassen</translation>
    </message>
    <message>
        <source>Frame the whole panel</source>
        <translation>Das ganze Bauteil einpassen</translation>
    </message>
    <message>
        <source>&amp;Grid</source>
        <translation>&amp;Gitter</translation>
    </message>
    <message>
        <source>Show the floor grid</source>
        <translation>Das Bodengitter anzeigen</translation>
    </message>
    <message>
        <source>&amp;Axes</source>
        <translation>&amp;Achsen</translation>
    </message>
    <message>
        <source>Show the X/Y/Z axes</source>
        <translation>Die X/Y/Z-Achsen anzeigen</translation>
    </message>
    <message>
        <source>F&amp;ootprints</source>
        <translation>Aufnahme&amp;flächen</translation>
    </message>
    <message>
        <source>Show the camera footprints on the panel</source>
        <translation>Die Aufnahmeflächen der Kamera auf dem Bauteil anzeigen</translation>
    </message>
    <message>
        <source>&amp;Cameras</source>
        <translation>&amp;Kameras</translation>
    </message>
    <message>
        <source>Show the camera frusta</source>
        <translation>Die Sichtpyramiden der Kameras anzeigen</translation>
    </message>
    <message>
        <source>G&amp;eodesics</source>
        <translation>G&amp;eodäten</translation>
    </message>
    <message>
        <source>Show the geodesics that reached the nodes</source>
        <translation>Die Geodäten anzeigen, die die Knoten erreicht haben</translation>
    </message>
    <message>
        <source>Coverage &amp;Heat Map</source>
        <translation>Abdeckungs-&amp;Heatmap</translation>
    </message>
    <message>
        <source>Colour the panel by how many viewpoints see it</source>
        <translation>Das Bauteil danach einfärben, von wie vielen Blickpunkten es gesehen wird</translation>
    </message>
    <message>
        <source>&amp;Plan</source>
        <translation>&amp;Planen</translation>
    </message>
    <message>
        <source>&amp;Pick Start Point</source>
        <translation>Startpunkt &amp;setzen</translation>
    </message>
    <message>
        <source>Click on the panel to place the start point (a right click places it at any time)</source>
        <translation>Auf das Bauteil klicken, um den Startpunkt zu setzen (ein Rechtsklick setzt ihn jederzeit)</translation>
    </message>
    <message>
        <source>&amp;New Start Session</source>
        <translation>&amp;Neue Startsitzung</translation>
    </message>
    <message>
        <source>Start another set from a new start point</source>
        <translation>Einen weiteren Satz von einem neuen Startpunkt aus beginnen</translation>
    </message>
    <message>
        <source>&amp;Generate Preview</source>
        <translation>&amp;Vorschau erzeugen</translation>
    </message>
    <message>
        <source>Run node insertion from the start point</source>
        <translation>Die Knoteneinfügung ab dem Startpunkt ausführen</translation>
    </message>
    <message>
        <source>&amp;Save Set</source>
        <translation>Satz s&amp;peichern</translation>
    </message>
    <message>
        <source>Keep the preview as a saved set</source>
        <translation>Die Vorschau als gespeicherten Satz übernehmen</translation>
    </message>
    <message>
        <source>pf &amp;+0.05</source>
        <translation>pf &amp;+0,05</translation>
    </message>
    <message>
        <source>Projection factor up: fewer viewpoints, less overlap</source>
        <translation>Projektionsfaktor erhöhen: weniger Blickpunkte, weniger Überlappung</translation>
    </message>
    <message>
        <source>pf &amp;−0.05</source>
        <translation>pf &amp;−0,05</translation>
    </message>
    <message>
        <source>Projection factor down: more viewpoints, more overlap</source>
        <translation>Projektionsfaktor verringern: mehr Blickpunkte, mehr Überlappung</translation>
    </message>
    <message>
        <source>Stoppage &amp;Criterion</source>
        <translation>Abbruch&amp;kriterium</translation>
    </message>
    <message>
        <source>&amp;Automatic Coverage</source>
        <translation>&amp;Automatische Abdeckung</translation>
    </message>
    <message>
        <source>&amp;Evaluate Coverage</source>
        <translation>Abdeckung a&amp;uswerten</translation>
    </message>
    <message>
        <source>Compute the coverage of the saved sets (heat map)</source>
        <translation>Die Abdeckung der gespeicherten Sätze berechnen (Heatmap)</translation>
    </message>
    <message>
        <source>&amp;Flip Outer Side</source>
        <translation>Außenseite &amp;wechseln</translation>
    </message>
    <message>
        <source>Inspect the side opposite to the face normals</source>
        <translation>Die den Flächennormalen abgewandte Seite prüfen</translation>
    </message>
    <message>
        <source>&amp;Travel</source>
        <translation>&amp;Verfahrweg</translation>
    </message>
    <message>
        <source>&amp;Plan Path</source>
        <translation>Verfahrweg &amp;planen</translation>
    </message>
    <message>
        <source>Order the saved viewpoints and plan the moves</source>
        <translation>Die gespeicherten Blickpunkte ordnen und die Verfahrbewegungen planen</translation>
    </message>
    <message>
        <source>Pla&amp;nner</source>
        <translation>&amp;Wegplaner</translation>
    </message>
    <message>
        <source>P&amp;ost-Processor</source>
        <translation>P&amp;ostprozessor</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>&amp;Tastenkürzel</translation>
    </message>
    <message>
        <source>List every shortcut</source>
        <translation>Alle Tastenkürzel auflisten</translation>
    </message>
    <message>
        <source>About &amp;Plugins</source>
        <translation>Über &amp;Plugins</translation>
    </message>
    <message>
        <source>Every plugin found, its state and any error</source>
        <translation>Alle gefundenen Plugins mit Status und etwaigen Fehlern</translation>
    </message>
    <message>
        <source>&amp;About GeoCover</source>
        <translation>Ü&amp;ber GeoCover</translation>
    </message>
    <message>
        <source>Version and licence</source>
        <translation>Version und Lizenz</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>Über &amp;Qt</translation>
    </message>
    <message>
        <source>The Qt version in use</source>
        <translation>Die verwendete Qt-Version</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Datei</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>Planen</translation>
    </message>
    <message>
        <source>View</source>
        <translation>Ansicht</translation>
    </message>
    <message>
        <source>Move panel</source>
        <translation>Bauteil verschieben</translation>
    </message>
    <message>
        <source>Flip inspected side</source>
        <translation>Geprüfte Seite wechseln</translation>
    </message>
    <message>
        <source>Add start session</source>
        <translation>Startsitzung hinzufügen</translation>
    </message>
    <message>
        <source>Remove start session</source>
        <translation>Startsitzung entfernen</translation>
    </message>
    <message>
        <source>Save set &quot;%1&quot;</source>
        <translation>Satz „%1“ speichern</translation>
    </message>
    <message>
        <source>Delete set &quot;%1&quot;</source>
        <translation>Satz „%1“ löschen</translation>
    </message>
    <message>
        <source>&amp;X-ray Cameras</source>
        <translation>Kameras im &amp;Röntgenblick</translation>
    </message>
    <message>
        <source>Show the cameras through the panel, also those under it</source>
        <translation>Die Kameras durch das Bauteil hindurch zeigen, auch die darunter</translation>
    </message>
    <message>
        <source>%1 — the key works in the 3-D view</source>
        <translation>%1 — die Taste wirkt in der 3D-Ansicht</translation>
    </message>
    <message>
        <source>Add grids and gap-filling viewpoints until the target share of the coverable zone is seen</source>
        <translation>Raster und Lückenfüller-Blickpunkte hinzufügen, bis der Zielanteil der erfassbaren Zone gesehen wird</translation>
    </message>
    <message>
        <source>F&amp;ill Gaps</source>
        <translation>&amp;Lücken füllen</translation>
    </message>
    <message>
        <source>Add single viewpoints where the saved sets leave the coverable zone unseen, up to the target</source>
        <translation>Einzelne Blickpunkte dort hinzufügen, wo die gespeicherten Sätze die erfassbare Zone ungesehen lassen, bis zum Ziel</translation>
    </message>
    <message>
        <source>&amp;Optimise Coverage</source>
        <translation>Abdeckung &amp;optimieren</translation>
    </message>
    <message>
        <source>Choose the fewest viewpoints from grid and normal candidates (set cover), with a lower bound</source>
        <translation>Die wenigsten Blickpunkte aus Raster- und Normalenkandidaten wählen (Mengenüberdeckung), mit unterer Schranke</translation>
    </message>
    <message>
        <source>Edit Inspection &amp;Zone</source>
        <translation>Prüf&amp;zone bearbeiten</translation>
    </message>
    <message>
        <source>Choose the faces that must be seen: patches, brush, box (the Inspection Zone dock)</source>
        <translation>Die Flächen wählen, die gesehen werden müssen: Flächenstücke, Pinsel, Rechteck (Andockfenster Prüfzone)</translation>
    </message>
    <message>
        <source>Export Repor&amp;t…</source>
        <translation>Berich&amp;t exportieren…</translation>
    </message>
    <message>
        <source>Write the inspection plan report (PDF or HTML)</source>
        <translation>Den Prüfplanbericht schreiben (PDF oder HTML)</translation>
    </message>
    <message>
        <source>&amp;Simulate Robot</source>
        <translation>Roboter &amp;simulieren</translation>
    </message>
    <message>
        <source>Simulate the robot&apos;s program over the travel path: collisions, flips and cycle time (the Travel dock)</source>
        <translation>Das Roboterprogramm über den Verfahrweg simulieren: Kollisionen, Konfigurationswechsel und Taktzeit (Fenster Verfahrweg)</translation>
    </message>
    <message>
        <source>Only &amp;Reachable Viewpoints</source>
        <translation>Nur e&amp;rreichbare Blickpunkte</translation>
    </message>
    <message>
        <source>Automatic Coverage, Fill Gaps and Optimise Coverage place only viewpoints the robot cell reaches, collision-free (needs a robot in the Robot dock)</source>
        <translation>Automatische Abdeckung, Lücken füllen und Abdeckung optimieren setzen nur Blickpunkte, die die Roboterzelle kollisionsfrei erreicht (braucht einen Roboter im Roboter-Dock)</translation>
    </message>
    <message>
        <source>Si&amp;mulation Settings…</source>
        <translation>Si&amp;mulationseinstellungen…</translation>
    </message>
    <message>
        <source>How the robot&apos;s program is simulated: collision margin, floor, camera body, home pose, joint speed, trigger time</source>
        <translation>Wie das Roboterprogramm simuliert wird: Kollisionsabstand, Boden, Kamerakörper, Grundstellung, Achsgeschwindigkeit, Auslösezeit</translation>
    </message>
</context>
<context>
    <name>RobotMeshes</name>
    <message>
        <source>link %1: mesh &apos;%2&apos; not found (looked for %3)</source>
        <translation>Glied %1: Netz &apos;%2&apos; nicht gefunden (gesucht: %3)</translation>
    </message>
    <message>
        <source>link %1: mesh &apos;%2&apos;: only STL meshes are drawn</source>
        <translation>Glied %1: Netz &apos;%2&apos;: nur STL-Netze werden gezeichnet</translation>
    </message>
    <message>
        <source>link %1: %2</source>
        <translation>Glied %1: %2</translation>
    </message>
    <message>
        <source>Robot %1: %2</source>
        <translation>Roboter %1: %2</translation>
    </message>
</context>
<context>
    <name>Screenshot</name>
    <message>
        <source>%1: the work did not finish in time</source>
        <translation>%1: die Berechnung wurde nicht rechtzeitig fertig</translation>
    </message>
    <message>
        <source>no 3-D view (%1): the screenshot shows the placeholder</source>
        <translation>keine 3D-Ansicht (%1): der Screenshot zeigt den Platzhalter</translation>
    </message>
    <message>
        <source>%1: nothing to capture</source>
        <translation>%1: nichts zu erfassen</translation>
    </message>
</context>
<context>
    <name>TravelRunner</name>
    <message>
        <source>travel: there are no visible saved viewpoints to visit</source>
        <translation>Verfahrweg: Es gibt keine sichtbaren gespeicherten Blickpunkte, die angefahren werden können</translation>
    </message>
    <message numerus="yes">
        <source>export: %n viewpoint(s) no longer lie on the panel (farther than %1 mm from it): delete those sets or plan them again</source>
        <translation>
            <numerusform>Export: %n Blickpunkt liegt nicht mehr auf dem Bauteil (weiter als %1 mm entfernt): Löschen Sie diese Sätze oder planen Sie sie neu</numerusform>
            <numerusform>Export: %n Blickpunkte liegen nicht mehr auf dem Bauteil (weiter als %1 mm entfernt): Löschen Sie diese Sätze oder planen Sie sie neu</numerusform>
        </translation>
    </message>
    <message>
        <source>export: the robot cell&apos;s program has not been simulated for this travel path</source>
        <translation>Export: Das Programm der Roboterzelle wurde für diesen Verfahrweg nicht simuliert</translation>
    </message>
    <message>
        <source>export: the post-processor&apos;s %1 would override what the robot cell sets (tool = camera mount, work object = from the base, approach = the path&apos;s clearance): set them back to their defaults</source>
        <translation>Export: %1 des Postprozessors würde überschreiben, was die Roboterzelle festlegt (Werkzeug = Kamerahalterung, Werkstück = aus der Basis, Anfahrt = Abstand des Wegs): setzen Sie sie auf ihre Standardwerte zurück</translation>
    </message>
    <message>
        <source>export: the travel path is out of date: %1; plan it again (Travel → Plan Path)</source>
        <translation>Export: Der Verfahrweg ist veraltet: %1; planen Sie ihn neu (Verfahrweg → Verfahrweg planen)</translation>
    </message>
</context>
<context>
    <name>geocover::document::Document</name>
    <message>
        <source>the document was replaced</source>
        <translation>das Dokument wurde ersetzt</translation>
    </message>
    <message>
        <source>the panel changed</source>
        <translation>das Bauteil wurde geändert</translation>
    </message>
    <message>
        <source>the panel moved</source>
        <translation>das Bauteil wurde verschoben</translation>
    </message>
    <message>
        <source>the inspected side changed</source>
        <translation>die geprüfte Seite wurde gewechselt</translation>
    </message>
    <message>
        <source>the camera changed</source>
        <translation>die Kamera wurde geändert</translation>
    </message>
    <message>
        <source>the planning settings changed</source>
        <translation>die Planungseinstellungen wurden geändert</translation>
    </message>
    <message>
        <source>the saved sets changed</source>
        <translation>die gespeicherten Sätze wurden geändert</translation>
    </message>
    <message>
        <source>Replace panel</source>
        <translation>Bauteil ersetzen</translation>
    </message>
    <message>
        <source>Import panel</source>
        <translation>Bauteil importieren</translation>
    </message>
    <message>
        <source>Re-import panel</source>
        <translation>Bauteil erneut importieren</translation>
    </message>
    <message>
        <source>Change camera</source>
        <translation>Kamera ändern</translation>
    </message>
    <message>
        <source>Change planning settings</source>
        <translation>Planungseinstellungen ändern</translation>
    </message>
    <message>
        <source>Move start point</source>
        <translation>Startpunkt verschieben</translation>
    </message>
    <message>
        <source>Rotate start direction</source>
        <translation>Startrichtung drehen</translation>
    </message>
    <message>
        <source>Change pf</source>
        <translation>pf ändern</translation>
    </message>
    <message>
        <source>Change criterion</source>
        <translation>Kriterium ändern</translation>
    </message>
    <message>
        <source>set %1</source>
        <translation>Satz %1</translation>
    </message>
    <message>
        <source>Rename set</source>
        <translation>Satz umbenennen</translation>
    </message>
    <message>
        <source>Recolour set</source>
        <translation>Satz umfärben</translation>
    </message>
    <message>
        <source>Show set</source>
        <translation>Satz einblenden</translation>
    </message>
    <message>
        <source>Hide set</source>
        <translation>Satz ausblenden</translation>
    </message>
    <message>
        <source>Clear sets</source>
        <translation>Alle Sätze entfernen</translation>
    </message>
    <message>
        <source>Change travel settings</source>
        <translation>Verfahrwegeinstellungen ändern</translation>
    </message>
    <message>
        <source>Change export settings</source>
        <translation>Exporteinstellungen ändern</translation>
    </message>
    <message>
        <source>superseded by a new request</source>
        <translation>durch eine neue Anforderung ersetzt</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <source>Automatic coverage</source>
        <translation>Automatische Abdeckung</translation>
    </message>
    <message>
        <source>auto %1</source>
        <translation>Auto %1</translation>
    </message>
    <message>
        <source>session %1: this preview is saved already; move or turn the start, or change pf, for a new one</source>
        <translation>Sitzung %1: Diese Vorschau ist bereits gespeichert; verschieben oder drehen Sie den Start oder ändern Sie pf für eine neue</translation>
    </message>
    <message>
        <source>session %1: every viewpoint of the preview is in a saved set already</source>
        <translation>Sitzung %1: Jeder Blickpunkt der Vorschau ist bereits in einem gespeicherten Satz</translation>
    </message>
    <message>
        <source>gap fill</source>
        <translation>Lückenfüllung</translation>
    </message>
    <message>
        <source>Edit inspection zone</source>
        <translation>Prüfzone bearbeiten</translation>
    </message>
    <message>
        <source>Reset inspection zone</source>
        <translation>Prüfzone zurücksetzen</translation>
    </message>
    <message>
        <source>the inspection zone changed</source>
        <translation>die Prüfzone hat sich geändert</translation>
    </message>
    <message>
        <source>the viewpoints changed</source>
        <translation>die Blickpunkte haben sich geändert</translation>
    </message>
    <message>
        <source>Change robot cell</source>
        <translation>Roboterzelle ändern</translation>
    </message>
    <message>
        <source>the robot cell changed</source>
        <translation>die Roboterzelle hat sich geändert</translation>
    </message>
    <message>
        <source>superseded by a new evaluation</source>
        <translation>durch eine neue Auswertung ersetzt</translation>
    </message>
    <message>
        <source>the sets, the panel or the camera changed</source>
        <translation>Sätze, Bauteil oder Kamera haben sich geändert</translation>
    </message>
    <message>
        <source>Place robot automatically</source>
        <translation>Roboter automatisch platzieren</translation>
    </message>
    <message>
        <source>robot placed at x %1, y %2 mm, yaw %3°: </source>
        <translation>Roboter platziert bei x %1, y %2 mm, Drehung %3°: </translation>
    </message>
    <message>
        <source>%1 of %2 viewpoints reachable</source>
        <translation>%1 von %2 Blickpunkten erreichbar</translation>
    </message>
    <message>
        <source>what was simulated changed</source>
        <translation>das Simulierte hat sich geändert</translation>
    </message>
    <message>
        <source>cycle time %1 s, %2 collision(s), %3 flip(s)</source>
        <translation>Taktzeit %1 s, %2 Kollision(en), %3 Konfigurationswechsel</translation>
    </message>
    <message>
        <source>robot placed at x %1, y %2, height %3 mm, yaw %4°: </source>
        <translation>Roboter platziert bei x %1, y %2, Höhe %3 mm, Drehung %4°: </translation>
    </message>
</context>
<context>
    <name>geocover::gui::AboutPluginsDialog</name>
    <message>
        <source>About Plugins</source>
        <translation>Über Plugins</translation>
    </message>
    <message>
        <source>Id</source>
        <translation>ID</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <source>Version</source>
        <translation>Version</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Datei</translation>
    </message>
    <message numerus="yes">
        <source>%n plugin(s) loaded.</source>
        <translation>
            <numerusform>%n Plugin geladen.</numerusform>
            <numerusform>%n Plugins geladen.</numerusform>
        </translation>
    </message>
    <message>
        <source>Plugins: %1 loaded, %2 not loaded.</source>
        <translation>Plugins: %1 geladen, %2 nicht geladen.</translation>
    </message>
    <message>
        <source>Searched: %1</source>
        <translation>Durchsuchte Ordner: %1</translation>
    </message>
</context>
<context>
    <name>geocover::gui::CoverageRegionsView</name>
    <message>
        <source>Region</source>
        <translation>Bereich</translation>
    </message>
    <message>
        <source>Area (cm²)</source>
        <translation>Fläche (cm²)</translation>
    </message>
    <message>
        <source>Centroid X, Y, Z (mm)</source>
        <translation>Schwerpunkt X, Y, Z (mm)</translation>
    </message>
    <message>
        <source>Click a region to fly the view there</source>
        <translation>Einen Bereich anklicken, um die Ansicht dorthin zu bewegen</translation>
    </message>
    <message numerus="yes">
        <source>Uncovered (%n)</source>
        <translation>
            <numerusform>Nicht erfasst (%n)</numerusform>
            <numerusform>Nicht erfasst (%n)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Uncoverable (%n)</source>
        <translation>
            <numerusform>Nicht erfassbar (%n)</numerusform>
            <numerusform>Nicht erfassbar (%n)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>geocover::gui::DocumentBinder</name>
    <message>
        <source>travel plan</source>
        <translation>Verfahrweg</translation>
    </message>
</context>
<context>
    <name>geocover::gui::HeatmapLegend</name>
    <message>
        <source>covered ×1</source>
        <translation>erfasst ×1</translation>
    </message>
    <message>
        <source>×2</source>
        <translation>×2</translation>
    </message>
    <message>
        <source>×3+</source>
        <translation>×3+</translation>
    </message>
    <message>
        <source>uncovered</source>
        <translation>nicht erfasst</translation>
    </message>
    <message>
        <source>uncoverable</source>
        <translation>nicht erfassbar</translation>
    </message>
    <message>
        <source>outside the zone</source>
        <translation>außerhalb der Zone</translation>
    </message>
    <message>
        <source>zone %1 % covered · coverable part %2 % · uncoverable %3 cm²</source>
        <translation>Zone %1 % erfasst · erfassbarer Teil %2 % · nicht erfassbar %3 cm²</translation>
    </message>
</context>
<context>
    <name>geocover::gui::MainWindow</name>
    <message>
        <source>Plugin %1 not loaded: %2</source>
        <translation>Plugin %1 nicht geladen: %2</translation>
    </message>
    <message>
        <source>No 3-D view: %1</source>
        <translation>Keine 3D-Ansicht: %1</translation>
    </message>
    <message>
        <source>Project</source>
        <translation>Projekt</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>Viewpoints</source>
        <translation>Blickpunkte</translation>
    </message>
    <message>
        <source>&lt;empty project&gt;</source>
        <translation>&lt;leeres Projekt&gt;</translation>
    </message>
    <message>
        <source>History</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <source>Messages</source>
        <translation>Meldungen</translation>
    </message>
    <message>
        <source>Panel point under the cursor</source>
        <translation>Bauteilpunkt unter dem Mauszeiger</translation>
    </message>
    <message>
        <source>Viewpoints in the preview and in the saved sets</source>
        <translation>Blickpunkte in der Vorschau und in den gespeicherten Sätzen</translation>
    </message>
    <message>
        <source>Coverage of the saved sets at the last evaluation</source>
        <translation>Abdeckung der gespeicherten Sätze bei der letzten Auswertung</translation>
    </message>
    <message>
        <source>Unit of all lengths (the panel was converted to it on import)</source>
        <translation>Längeneinheit (das Bauteil wurde beim Import in diese Einheit umgerechnet)</translation>
    </message>
    <message>
        <source>X %1  Y %2  Z %3 mm</source>
        <translation>X %1  Y %2  Z %3 mm</translation>
    </message>
    <message>
        <source>Preview: %1</source>
        <translation>Vorschau: %1</translation>
    </message>
    <message>
        <source>Preview %1 · saved %2 in %3 sets</source>
        <translation>Vorschau %1 · gespeichert %2 (Sätze: %3)</translation>
    </message>
    <message>
        <source>Coverage %1 %</source>
        <translation>Abdeckung %1 %</translation>
    </message>
    <message>
        <source>Coverage —</source>
        <translation>Abdeckung —</translation>
    </message>
    <message>
        <source>Units: mm</source>
        <translation>Einheit: mm</translation>
    </message>
    <message>
        <source>Units: mm (imported from %1)</source>
        <translation>Einheit: mm (umgerechnet aus %1)</translation>
    </message>
    <message>
        <source>%1 files (%2)</source>
        <translation>%1-Dateien (%2)</translation>
    </message>
    <message>
        <source>%1…</source>
        <translation>%1…</translation>
    </message>
    <message>
        <source>Import a %1 panel</source>
        <translation>Ein %1-Bauteil importieren</translation>
    </message>
    <message>
        <source>Panels (%1)</source>
        <translation>Bauteile (%1)</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <source>%1[*] — GeoCover</source>
        <translation>%1[*] — GeoCover</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <source>The project has unsaved changes. Save them before closing it?</source>
        <translation>Das Projekt enthält ungespeicherte Änderungen. Sollen sie vor dem Schließen gespeichert werden?</translation>
    </message>
    <message>
        <source>Open Project or Panel</source>
        <translation>Projekt oder Bauteil öffnen</translation>
    </message>
    <message>
        <source>All files (*)</source>
        <translation>Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Import Panel</source>
        <translation>Bauteil importieren</translation>
    </message>
    <message>
        <source>Opening project</source>
        <translation>Projekt wird geöffnet</translation>
    </message>
    <message>
        <source>Importing panel</source>
        <translation>Bauteil wird importiert</translation>
    </message>
    <message>
        <source>Building sample panel</source>
        <translation>Beispielbauteil wird erzeugt</translation>
    </message>
    <message>
        <source>Loading cancelled</source>
        <translation>Laden abgebrochen</translation>
    </message>
    <message>
        <source>Cannot open</source>
        <translation>Öffnen nicht möglich</translation>
    </message>
    <message>
        <source>Imported %1: %2 triangles</source>
        <translation>%1 importiert: %2 Dreiecke</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>Cannot save</source>
        <translation>Speichern nicht möglich</translation>
    </message>
    <message>
        <source>Save Project As</source>
        <translation>Projekt speichern unter</translation>
    </message>
    <message>
        <source>travel plan</source>
        <translation>Verfahrweg</translation>
    </message>
    <message>
        <source>Export Program (%1)</source>
        <translation>Programm exportieren (%1)</translation>
    </message>
    <message>
        <source>%1 programs (*.%2)</source>
        <translation>%1-Programme (*.%2)</translation>
    </message>
    <message>
        <source>Exported %1 file(s): %2</source>
        <translation>%1 Datei(en) exportiert: %2</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>%1 exportiert</translation>
    </message>
    <message>
        <source>Cannot export</source>
        <translation>Export nicht möglich</translation>
    </message>
    <message>
        <source>The new language applies when GeoCover is started again</source>
        <translation>Die neue Sprache wird beim nächsten Start von GeoCover wirksam</translation>
    </message>
    <message>
        <source>Recover unsaved work</source>
        <translation>Ungespeicherte Arbeit wiederherstellen</translation>
    </message>
    <message>
        <source>GeoCover found unsaved work from %1. Recover it?</source>
        <translation>GeoCover hat ungespeicherte Arbeit vom %1 gefunden. Wiederherstellen?</translation>
    </message>
    <message>
        <source>Cannot recover</source>
        <translation>Wiederherstellen nicht möglich</translation>
    </message>
    <message>
        <source>Click on the panel to place the start point</source>
        <translation>Auf das Bauteil klicken, um den Startpunkt zu setzen</translation>
    </message>
    <message>
        <source>New start session: right-click the panel to place it</source>
        <translation>Neue Startsitzung: Rechtsklick auf das Bauteil setzt ihren Startpunkt</translation>
    </message>
    <message>
        <source>About GeoCover</source>
        <translation>Über GeoCover</translation>
    </message>
    <message>
        <source>&lt;h3&gt;GeoCover %1&lt;/h3&gt;&lt;p&gt;Camera viewpoints and robot paths for the non-destructive inspection of curved panels, after Chatterjee and Issac (Applied Sciences, 2024), with straightest geodesics on the triangle mesh.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;GeoCover %1&lt;/h3&gt;&lt;p&gt;Kamerablickpunkte und Roboterbahnen für die zerstörungsfreie Prüfung gekrümmter Bauteile, nach Chatterjee und Issac (Applied Sciences, 2024), mit geradesten Geodäten auf dem Dreiecksnetz.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Place a start point first: right-click on the panel</source>
        <translation>Zuerst einen Startpunkt setzen: Rechtsklick auf das Bauteil</translation>
    </message>
    <message>
        <source>Automatic coverage</source>
        <translation>Automatische Abdeckung</translation>
    </message>
    <message>
        <source>No criterion plugin is loaded</source>
        <translation>Kein Kriterien-Plugin geladen</translation>
    </message>
    <message>
        <source>Evaluating coverage</source>
        <translation>Abdeckung wird ausgewertet</translation>
    </message>
    <message>
        <source>Coverage evaluation cancelled</source>
        <translation>Auswertung der Abdeckung abgebrochen</translation>
    </message>
    <message>
        <source>Coverage %1 %, mean overlap %2, %3 uncovered regions</source>
        <translation>Abdeckung %1 %, mittlere Überlappung %2, nicht abgedeckte Bereiche: %3</translation>
    </message>
    <message>
        <source>Travel path (%1): %2 viewpoints, %3 mm, %4 s</source>
        <translation>Verfahrweg (%1): %2 Blickpunkte, %3 mm, %4 s</translation>
    </message>
    <message>
        <source>%1 link(s) of the travel path still cross the panel</source>
        <translation>Verbindungen des Verfahrwegs, die das Bauteil noch durchdringen: %1</translation>
    </message>
    <message>
        <source>Travel</source>
        <translation>Verfahrweg</translation>
    </message>
    <message>
        <source>%1 works in the 3-D view: click the view first</source>
        <translation>%1 wirkt in der 3D-Ansicht: Klicken Sie zuerst in die Ansicht</translation>
    </message>
    <message>
        <source>Other Formats</source>
        <translation>Weitere Formate</translation>
    </message>
    <message numerus="yes">
        <source>The project has %n saved set(s) with %1 viewpoints on the current panel.

Keep them: each viewpoint is moved onto the new panel; those farther than %2 mm from it are dropped.
Start over: the saved sets are deleted.

Either can be undone.</source>
        <translation>
            <numerusform>Das Projekt hat %n gespeicherten Satz mit %1 Blickpunkten auf dem aktuellen Bauteil.

Behalten: Jeder Blickpunkt wird auf das neue Bauteil verschoben; die weiter als %2 mm davon entfernten werden verworfen.
Neu beginnen: Die gespeicherten Sätze werden gelöscht.

Beides lässt sich rückgängig machen.</numerusform>
            <numerusform>Das Projekt hat %n gespeicherte Sätze mit %1 Blickpunkten auf dem aktuellen Bauteil.

Behalten: Jeder Blickpunkt wird auf das neue Bauteil verschoben; die weiter als %2 mm davon entfernten werden verworfen.
Neu beginnen: Die gespeicherten Sätze werden gelöscht.

Beides lässt sich rückgängig machen.</numerusform>
        </translation>
    </message>
    <message>
        <source>Keep Sets</source>
        <translation>Sätze behalten</translation>
    </message>
    <message>
        <source>Start Over</source>
        <translation>Neu beginnen</translation>
    </message>
    <message>
        <source>Import cancelled: the panel was not replaced</source>
        <translation>Import abgebrochen: Das Bauteil wurde nicht ersetzt</translation>
    </message>
    <message>
        <source>Saved sets moved onto the new panel: %1 viewpoints kept, %2 dropped (farther than %3 mm), %4 set(s) left empty and deleted</source>
        <translation>Gespeicherte Sätze auf das neue Bauteil verschoben: %1 Blickpunkte behalten, %2 verworfen (weiter als %3 mm), %4 Satz/Sätze leer geblieben und gelöscht</translation>
    </message>
    <message>
        <source>Orbit</source>
        <translation>Umkreisen</translation>
    </message>
    <message>
        <source>Left drag</source>
        <translation>Ziehen mit der linken Taste</translation>
    </message>
    <message>
        <source>Pan</source>
        <translation>Verschieben</translation>
    </message>
    <message>
        <source>Middle drag, or Shift + left drag</source>
        <translation>Ziehen mit der mittleren Taste oder Umschalt + linke Taste</translation>
    </message>
    <message>
        <source>Zoom at the cursor</source>
        <translation>Zoomen am Mauszeiger</translation>
    </message>
    <message>
        <source>Wheel</source>
        <translation>Mausrad</translation>
    </message>
    <message>
        <source>Place the start point</source>
        <translation>Startpunkt setzen</translation>
    </message>
    <message>
        <source>Right click on the panel</source>
        <translation>Rechtsklick auf das Bauteil</translation>
    </message>
    <message>
        <source>Turn the start direction 5°</source>
        <translation>Startrichtung um 5° drehen</translation>
    </message>
    <message>
        <source>Wheel with the right button held</source>
        <translation>Mausrad bei gedrückter rechter Taste</translation>
    </message>
    <message>
        <source>Select a camera (and its row)</source>
        <translation>Eine Kamera (und ihre Zeile) auswählen</translation>
    </message>
    <message>
        <source>Left click on it</source>
        <translation>Linksklick darauf</translation>
    </message>
    <message>
        <source>Single-key shortcuts (P, G, H, F, 0–3, +, −)</source>
        <translation>Einzeltasten-Kürzel (P, G, H, F, 0–3, +, −)</translation>
    </message>
    <message>
        <source>Work while the 3-D view has the focus: click it first</source>
        <translation>Wirken, solange die 3D-Ansicht den Fokus hat: zuerst hineinklicken</translation>
    </message>
    <message>
        <source>Mouse in the 3-D view</source>
        <translation>Maus in der 3D-Ansicht</translation>
    </message>
    <message>
        <source>to </source>
        <translation>bis </translation>
    </message>
    <message>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <source>Plan path</source>
        <translation>Weg planen</translation>
    </message>
    <message>
        <source>Coverage planning: %1 sets added, %2 % of the coverable zone seen, %3 % of the zone (%4)</source>
        <translation>Abdeckungsplanung: %1 Sätze hinzugefügt, %2 % der erfassbaren Zone gesehen, %3 % der Zone (%4)</translation>
    </message>
    <message>
        <source>Coverage planning stopped: %1</source>
        <translation>Abdeckungsplanung abgebrochen: %1</translation>
    </message>
    <message>
        <source>Optimiser: no plan from its candidates needs fewer than %1 viewpoints (LP lower bound)</source>
        <translation>Optimierer: kein Plan aus seinen Kandidaten kommt mit weniger als %1 Blickpunkten aus (untere LP-Schranke)</translation>
    </message>
    <message>
        <source>Automatic Coverage, Fill Gaps and Optimise Coverage plan until this much of the coverable zone is seen</source>
        <translation>Automatische Abdeckung, Lücken füllen und Abdeckung optimieren planen, bis so viel der erfassbaren Zone gesehen wird</translation>
    </message>
    <message>
        <source>Filling gaps</source>
        <translation>Lücken werden gefüllt</translation>
    </message>
    <message>
        <source>Optimising coverage</source>
        <translation>Abdeckung wird optimiert</translation>
    </message>
    <message>
        <source>Coverage Regions</source>
        <translation>Abdeckungsbereiche</translation>
    </message>
    <message>
        <source>Inspection Zone</source>
        <translation>Prüfzone</translation>
    </message>
    <message>
        <source>Inspection zone: %1</source>
        <translation>Prüfzone: %1</translation>
    </message>
    <message>
        <source>Export Report</source>
        <translation>Bericht exportieren</translation>
    </message>
    <message>
        <source>PDF report (*.pdf);;HTML report (*.html)</source>
        <translation>PDF-Bericht (*.pdf);;HTML-Bericht (*.html)</translation>
    </message>
    <message>
        <source>Cannot export the report</source>
        <translation>Der Bericht kann nicht exportiert werden</translation>
    </message>
    <message>
        <source>Report written: %1</source>
        <translation>Bericht geschrieben: %1</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <source>Coverage: %1</source>
        <translation>Abdeckung: %1</translation>
    </message>
    <message>
        <source>The robot program was not simulated: %1</source>
        <translation>Das Roboterprogramm wurde nicht simuliert: %1</translation>
    </message>
    <message>
        <source>The robot cannot run this program as it is: %1 unreachable viewpoint(s), %2 colliding move(s) (%3). Export it anyway, without the configuration of those viewpoints?</source>
        <translation>Der Roboter kann dieses Programm so nicht ausführen: %1 unerreichbare(r) Blickpunkt(e), %2 kollidierende Bewegung(en) (%3). Trotzdem exportieren, ohne die Konfiguration dieser Blickpunkte?</translation>
    </message>
    <message>
        <source>Export Program</source>
        <translation>Programm exportieren</translation>
    </message>
    <message>
        <source>Export Anyway</source>
        <translation>Trotzdem exportieren</translation>
    </message>
    <message>
        <source>Exported anyway: %1</source>
        <translation>Trotzdem exportiert: %1</translation>
    </message>
    <message>
        <source>%1 % of the coverable zone</source>
        <translation>%1 % der erfassbaren Zone</translation>
    </message>
    <message>
        <source>Automatic Coverage: %1</source>
        <translation>Automatische Abdeckung: %1</translation>
    </message>
    <message>
        <source>Reachable viewpoints only: %1 % of the coverable zone is out of the robot&apos;s reach; %2 % of the reachable part seen</source>
        <translation>Nur erreichbare Blickpunkte: %1 % der abdeckbaren Zone liegen außer Reichweite des Roboters; %2 % des erreichbaren Teils gesehen</translation>
    </message>
    <message>
        <source>%1, reachable viewpoints only</source>
        <translation>%1, nur erreichbare Blickpunkte</translation>
    </message>
    <message>
        <source>Export Program: the travel path was out of date (%1); planned it again</source>
        <translation>Programm exportieren: der Verfahrweg war veraltet (%1); neu geplant</translation>
    </message>
</context>
<context>
    <name>geocover::gui::MessageLog</name>
    <message>
        <source>Time</source>
        <translation>Zeit</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Meldung</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Leeren</translation>
    </message>
</context>
<context>
    <name>geocover::gui::PanelLoader</name>
    <message>
        <source>Importing %1</source>
        <translation>%1 wird importiert</translation>
    </message>
    <message>
        <source>Building the %1 panel</source>
        <translation>Bauteil %1 wird erzeugt</translation>
    </message>
    <message>
        <source>Opening %1</source>
        <translation>%1 wird geöffnet</translation>
    </message>
    <message>
        <source>Importing %1: %2 %</source>
        <translation>Importiere %1: %2 %</translation>
    </message>
    <message>
        <source>loading %1</source>
        <translation>Laden von %1</translation>
    </message>
    <message>
        <source>building the %1 panel</source>
        <translation>Erzeugen des Bauteils %1</translation>
    </message>
    <message>
        <source>opening %1</source>
        <translation>Öffnen von %1</translation>
    </message>
</context>
<context>
    <name>geocover::gui::ParameterForm</name>
    <message>
        <source>No parameters.</source>
        <translation>Keine Parameter.</translation>
    </message>
</context>
<context>
    <name>geocover::gui::ParametersPanel</name>
    <message>
        <source>Camera</source>
        <translation>Kamera</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Image width in pixels</source>
        <translation>Bildbreite in Pixeln</translation>
    </message>
    <message>
        <source>Image height in pixels</source>
        <translation>Bildhöhe in Pixeln</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source>Vertical field of view</source>
        <translation>Vertikales Sichtfeld</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Stand-off d0: distance from the surface along the normal</source>
        <translation>Arbeitsabstand d0: Abstand von der Oberfläche entlang der Normalen</translation>
    </message>
    <message>
        <source>A fold sharper than this ends a geodesic (sharp edges bound the grid)</source>
        <translation>Ein Knick, der schärfer ist als dieser Winkel, beendet eine Geodäte (scharfe Kanten begrenzen das Gitter)</translation>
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
        <source>Vertical FOV</source>
        <translation>Vertikales Sichtfeld</translation>
    </message>
    <message>
        <source>Stand-off d0</source>
        <translation>Arbeitsabstand d0</translation>
    </message>
    <message>
        <source>Search angle</source>
        <translation>Suchwinkel</translation>
    </message>
    <message>
        <source>Start session</source>
        <translation>Startsitzung</translation>
    </message>
    <message>
        <source>Projection factor pf: above 1 leaves gaps between footprints, below 1 overlaps them</source>
        <translation>Projektionsfaktor pf: über 1 entstehen Lücken zwischen den Aufnahmeflächen, unter 1 überlappen sie sich</translation>
    </message>
    <message>
        <source>Start direction, turned about the normal (right button + wheel)</source>
        <translation>Startrichtung, um die Normale gedreht (rechte Maustaste + Mausrad)</translation>
    </message>
    <message>
        <source>Stoppage criterion: when node insertion stops growing the grid</source>
        <translation>Abbruchkriterium: wann die Knoteneinfügung aufhört, das Gitter zu erweitern</translation>
    </message>
    <message>
        <source>Projection factor</source>
        <translation>Projektionsfaktor</translation>
    </message>
    <message>
        <source>Start angle</source>
        <translation>Startwinkel</translation>
    </message>
    <message>
        <source>Criterion</source>
        <translation>Kriterium</translation>
    </message>
</context>
<context>
    <name>geocover::gui::PreferencesDialog</name>
    <message>
        <source>Preferences</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <source>System default</source>
        <translation>Systemsprache</translation>
    </message>
    <message>
        <source>A change of language applies after a restart.</source>
        <translation>Eine Sprachänderung wird nach einem Neustart wirksam.</translation>
    </message>
    <message>
        <source>Off</source>
        <translation>Aus</translation>
    </message>
    <message>
        <source> min</source>
        <translation> min</translation>
    </message>
    <message>
        <source>Compute the preview after every change</source>
        <translation>Vorschau nach jeder Änderung berechnen</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Length of the start direction line drawn on the panel</source>
        <translation>Länge der auf dem Bauteil gezeichneten Startrichtungslinie</translation>
    </message>
    <message>
        <source>Language:</source>
        <translation>Sprache:</translation>
    </message>
    <message>
        <source>Autosave every:</source>
        <translation>Automatisch speichern alle:</translation>
    </message>
    <message>
        <source>Preview:</source>
        <translation>Vorschau:</translation>
    </message>
    <message>
        <source>Start line length:</source>
        <translation>Länge der Startlinie:</translation>
    </message>
    <message>
        <source>Draw every saved set in the paper&apos;s yellow</source>
        <translation>Jeden gespeicherten Satz im Gelb des Artikels zeichnen</translation>
    </message>
    <message>
        <source>Off: each saved set in its own colour, as in the Project tree</source>
        <translation>Aus: jeder gespeicherte Satz in seiner eigenen Farbe, wie im Projektbaum</translation>
    </message>
    <message>
        <source>Saved sets:</source>
        <translation>Gespeicherte Sätze:</translation>
    </message>
    <message>
        <source>None: the robot library only</source>
        <translation>Keiner: nur die Roboterbibliothek</translation>
    </message>
    <message>
        <source>A folder of your own robot URDF files, offered in the Robot dock beside the robot library</source>
        <translation>Ein Ordner mit eigenen Roboter-URDF-Dateien, im Roboter-Fenster neben der Roboterbibliothek angeboten</translation>
    </message>
    <message>
        <source>Robots folder:</source>
        <translation>Roboterordner:</translation>
    </message>
</context>
<context>
    <name>geocover::gui::ProjectTree</name>
    <message>
        <source>Panel</source>
        <translation>Bauteil</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>Sitzungen</translation>
    </message>
    <message>
        <source>Saved sets</source>
        <translation>Gespeicherte Sätze</translation>
    </message>
    <message>
        <source>Travel plan</source>
        <translation>Verfahrweg</translation>
    </message>
    <message>
        <source>Rename…</source>
        <translation>Umbenennen…</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>none</source>
        <translation>keines</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Datei</translation>
    </message>
    <message>
        <source>Triangles</source>
        <translation>Dreiecke</translation>
    </message>
    <message>
        <source>Units</source>
        <translation>Einheit</translation>
    </message>
    <message>
        <source>Planner</source>
        <translation>Planer</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>Punkte</translation>
    </message>
    <message>
        <source>Length</source>
        <translation>Länge</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>Cycle time</source>
        <translation>Taktzeit</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>not planned</source>
        <translation>nicht geplant</translation>
    </message>
    <message>
        <source>no criterion</source>
        <translation>kein Kriterium</translation>
    </message>
    <message>
        <source>Session %1 — pf %2, %3</source>
        <translation>Sitzung %1 — pf %2; %3</translation>
    </message>
    <message>
        <source>start %1, %2, %3 mm</source>
        <translation>Start %1; %2; %3 mm</translation>
    </message>
    <message>
        <source>no start point</source>
        <translation>kein Startpunkt</translation>
    </message>
    <message>
        <source>Start angle %1°</source>
        <translation>Startwinkel %1°</translation>
    </message>
    <message numerus="yes">
        <source>%n viewpoint(s)</source>
        <translation>
            <numerusform>%n Blickpunkt</numerusform>
            <numerusform>%n Blickpunkte</numerusform>
        </translation>
    </message>
    <message>
        <source>pf %1, %2</source>
        <translation>pf %1; %2</translation>
    </message>
    <message>
        <source>Set Colour</source>
        <translation>Farbe des Satzes</translation>
    </message>
    <message>
        <source>Colour…</source>
        <translation>Farbe…</translation>
    </message>
</context>
<context>
    <name>geocover::gui::ReachText</name>
    <message>
        <source>reachable</source>
        <translation>erreichbar</translation>
    </message>
    <message>
        <source>singular</source>
        <translation>singulär</translation>
    </message>
    <message>
        <source>joint limits</source>
        <translation>Achsgrenzen</translation>
    </message>
    <message>
        <source>out of reach</source>
        <translation>außer Reichweite</translation>
    </message>
    <message>
        <source>Reachable within the joint limits, away from singularities.</source>
        <translation>Erreichbar innerhalb der Achsgrenzen, fern von Singularitäten.</translation>
    </message>
    <message>
        <source>Singular: every solution within the limits is too close to a singularity.</source>
        <translation>Singulär: jede Lösung innerhalb der Grenzen liegt zu nah an einer Singularität.</translation>
    </message>
    <message>
        <source>Joint limits: the pose has solutions, none inside the limits and margin.</source>
        <translation>Achsgrenzen: die Pose hat Lösungen, keine innerhalb der Grenzen und des Abstands.</translation>
    </message>
    <message>
        <source>Out of reach: no joint solution reaches this pose.</source>
        <translation>Außer Reichweite: keine Achslösung erreicht diese Pose.</translation>
    </message>
    <message>
        <source>shoulder %1, elbow %2, wrist %3</source>
        <translation>Schulter %1, Ellbogen %2, Handgelenk %3</translation>
    </message>
    <message>
        <source>back</source>
        <translation>hinten</translation>
    </message>
    <message>
        <source>front</source>
        <translation>vorne</translation>
    </message>
    <message>
        <source>down</source>
        <translation>unten</translation>
    </message>
    <message>
        <source>up</source>
        <translation>oben</translation>
    </message>
    <message>
        <source>flipped</source>
        <translation>gedreht</translation>
    </message>
    <message>
        <source>not flipped</source>
        <translation>nicht gedreht</translation>
    </message>
    <message>
        <source> (KUKA S %1, T %2)</source>
        <translation> (KUKA S %1, T %2)</translation>
    </message>
    <message>
        <source> (ABB confdata %1, %2, %3, %4)</source>
        <translation> (ABB confdata %1, %2, %3, %4)</translation>
    </message>
    <message>
        <source>Joints (°): %1</source>
        <translation>Achsen (°): %1</translation>
    </message>
    <message>
        <source>Configuration: %1</source>
        <translation>Konfiguration: %1</translation>
    </message>
    <message>
        <source>Camera roll: %1°</source>
        <translation>Kameradrehung: %1°</translation>
    </message>
    <message>
        <source>Score: %1 (limit margin %2°, wrist %3°, manipulability %4)</source>
        <translation>Bewertung: %1 (Grenzabstand %2°, Handgelenk %3°, Manipulierbarkeit %4)</translation>
    </message>
</context>
<context>
    <name>geocover::gui::RecentFiles</name>
    <message>
        <source>No recent files</source>
        <translation>Keine zuletzt geöffneten Dateien</translation>
    </message>
    <message>
        <source>Clear Menu</source>
        <translation>Liste leeren</translation>
    </message>
</context>
<context>
    <name>geocover::gui::ReportExporter</name>
    <message>
        <source>Another task is running; export the report when it has finished.</source>
        <translation>Eine andere Aufgabe läuft; exportieren Sie den Bericht, wenn sie beendet ist.</translation>
    </message>
    <message>
        <source>There is nothing to report yet: the project has no saved viewpoints.</source>
        <translation>Noch nichts zu berichten: Das Projekt hat keine gespeicherten Blickpunkte.</translation>
    </message>
    <message>
        <source>Writing the report</source>
        <translation>Bericht wird geschrieben</translation>
    </message>
    <message>
        <source>writing the report</source>
        <translation>Schreiben des Berichts</translation>
    </message>
</context>
<context>
    <name>geocover::gui::RobotDock</name>
    <message>
        <source>Also turned 180° about the optical axis</source>
        <translation>Auch um 180° um die optische Achse gedreht</translation>
    </message>
    <message>
        <source>Check Reachability</source>
        <translation>Erreichbarkeit prüfen</translation>
    </message>
    <message>
        <source>Place Robot Automatically</source>
        <translation>Roboter automatisch platzieren</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>The robot of the cell: the robot library (and the robots folder of Preferences), or a URDF file</source>
        <translation>Der Roboter der Zelle: aus der Roboterbibliothek (und dem Roboterordner der Einstellungen) oder eine URDF-Datei</translation>
    </message>
    <message>
        <source>URDF…</source>
        <translation>URDF…</translation>
    </message>
    <message>
        <source>Use a robot from a URDF file</source>
        <translation>Einen Roboter aus einer URDF-Datei verwenden</translation>
    </message>
    <message>
        <source>Automatic</source>
        <translation>Automatisch</translation>
    </message>
    <message>
        <source>Inverse kinematics: automatic takes opw (closed form) where it applies, else kdl (numeric)</source>
        <translation>Inverse Kinematik: automatisch nimmt opw (geschlossen), wo es passt, sonst kdl (numerisch)</translation>
    </message>
    <message>
        <source>Robot:</source>
        <translation>Roboter:</translation>
    </message>
    <message>
        <source>Solver:</source>
        <translation>Löser:</translation>
    </message>
    <message>
        <source>Base in the world, camera on the flange</source>
        <translation>Sockel in der Welt, Kamera am Flansch</translation>
    </message>
    <message>
        <source>Base</source>
        <translation>Sockel</translation>
    </message>
    <message>
        <source>Camera mount</source>
        <translation>Kamerahalterung</translation>
    </message>
    <message>
        <source>x, y, z (mm) and A, B, C (degrees) with R = Rz(A)·Ry(B)·Rx(C); the mount is the camera frame in tool0</source>
        <translation>x, y, z (mm) und A, B, C (Grad) mit R = Rz(A)·Ry(B)·Rx(C); die Halterung ist das Kamerasystem in tool0</translation>
    </message>
    <message>
        <source>The footprint is symmetric: the robot may hold the camera either way</source>
        <translation>Der Bildausschnitt ist symmetrisch: der Roboter darf die Kamera in beiden Lagen halten</translation>
    </message>
    <message>
        <source>Every joint stays this far inside its limits</source>
        <translation>Jede Achse bleibt so weit innerhalb ihrer Grenzen</translation>
    </message>
    <message>
        <source>Joints 4 and 6 closer to parallel than this are singular</source>
        <translation>Achsen 4 und 6 näher an parallel als dies sind singulär</translation>
    </message>
    <message>
        <source>Normalised manipulability below this is singular</source>
        <translation>Normierte Manipulierbarkeit darunter ist singulär</translation>
    </message>
    <message>
        <source>Viewpoint:</source>
        <translation>Blickpunkt:</translation>
    </message>
    <message>
        <source>Limit margin:</source>
        <translation>Grenzabstand:</translation>
    </message>
    <message>
        <source>Wrist singularity:</source>
        <translation>Handgelenk-Singularität:</translation>
    </message>
    <message>
        <source>Min. manipulability:</source>
        <translation>Min. Manipulierbarkeit:</translation>
    </message>
    <message>
        <source>No robot</source>
        <translation>Kein Roboter</translation>
    </message>
    <message>
        <source>Robot URDF File</source>
        <translation>Roboter-URDF-Datei</translation>
    </message>
    <message>
        <source>URDF files (*.urdf);;All files (*)</source>
        <translation>URDF-Dateien (*.urdf);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Robot: %1</source>
        <translation>Roboter: %1</translation>
    </message>
    <message>
        <source>Choose a robot to check which viewpoints it reaches.</source>
        <translation>Einen Roboter wählen, um zu prüfen, welche Blickpunkte er erreicht.</translation>
    </message>
    <message>
        <source>Working…</source>
        <translation>In Arbeit…</translation>
    </message>
    <message>
        <source>%1 of %2 viewpoints reachable (singular %3, joint limits %4, out of reach %5); solver %6</source>
        <translation>%1 von %2 Blickpunkten erreichbar (singulär %3, Achsgrenzen %4, außer Reichweite %5); Löser %6</translation>
    </message>
    <message>
        <source>Not checked yet.</source>
        <translation>Noch nicht geprüft.</translation>
    </message>
    <message>
        <source>Last run: %1.</source>
        <translation>Letzter Lauf: %1.</translation>
    </message>
    <message>
        <source>Base map: %1 floor cells, best %2 of %3 reachable.</source>
        <translation>Sockelkarte: %1 Bodenzellen, beste %2 von %3 erreichbar.</translation>
    </message>
    <message>
        <source>When a viewpoint is not reachable as planned: also try it turned up to this much about the optical axis (0: off)</source>
        <translation>Wenn ein Blickpunkt wie geplant nicht erreichbar ist: ihn auch um bis zu so viel um die optische Achse gedreht versuchen (0: aus)</translation>
    </message>
    <message>
        <source>When a viewpoint is not reachable as planned: also try the optical axis tilted up to this much, still looking at the same surface point (0: off)</source>
        <translation>Wenn ein Blickpunkt wie geplant nicht erreichbar ist: die optische Achse auch um bis zu so viel geneigt versuchen, auf denselben Flächenpunkt blickend (0: aus)</translation>
    </message>
    <message>
        <source>When a viewpoint is not reachable as planned: also try the camera this much nearer or farther, within the camera&apos;s depth band (0: off)</source>
        <translation>Wenn ein Blickpunkt wie geplant nicht erreichbar ist: die Kamera auch um so viel näher oder ferner versuchen, innerhalb ihres Tiefenbereichs (0: aus)</translation>
    </message>
    <message>
        <source>Grid spacing of Place Robot Automatically on the floor</source>
        <translation>Rasterabstand von „Roboter automatisch platzieren“ auf dem Boden</translation>
    </message>
    <message>
        <source>Place Robot Automatically turns the base from this yaw ...</source>
        <translation>„Roboter automatisch platzieren“ dreht den Sockel von diesem Gierwinkel …</translation>
    </message>
    <message>
        <source>... to this yaw (a full turn: every direction)</source>
        <translation>… bis zu diesem (eine volle Drehung: jede Richtung)</translation>
    </message>
    <message>
        <source>Yaw step of Place Robot Automatically</source>
        <translation>Gierwinkelschritt von „Roboter automatisch platzieren“</translation>
    </message>
    <message>
        <source>to</source>
        <translation>bis</translation>
    </message>
    <message>
        <source>step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <source>Roll tolerance ±:</source>
        <translation>Rolltoleranz ±:</translation>
    </message>
    <message>
        <source>Tilt tolerance ±:</source>
        <translation>Neigungstoleranz ±:</translation>
    </message>
    <message>
        <source>Stand-off tolerance ±:</source>
        <translation>Abstandstoleranz ±:</translation>
    </message>
    <message>
        <source>Placement step:</source>
        <translation>Platzierungsschritt:</translation>
    </message>
    <message>
        <source>Placement yaw:</source>
        <translation>Platzierungs-Gierwinkel:</translation>
    </message>
    <message>
        <source>With a height step: Place Robot Automatically tries base heights (pedestals) from this ...</source>
        <translation>Mit Höhenschritt: „Roboter automatisch platzieren“ probiert Sockelhöhen ab dieser …</translation>
    </message>
    <message>
        <source>... to this height</source>
        <translation>… bis zu dieser Höhe</translation>
    </message>
    <message>
        <source>Height step of Place Robot Automatically (off: the base keeps its z)</source>
        <translation>Höhenschritt von „Roboter automatisch platzieren“ (aus: der Sockel behält sein z)</translation>
    </message>
    <message>
        <source>off</source>
        <translation>aus</translation>
    </message>
    <message>
        <source>Placement height:</source>
        <translation>Platzierungshöhe:</translation>
    </message>
    <message>
        <source>Search the base position on the floor (x, y and yaw, and the height with a height step) where the most viewpoints are reachable; one undo step</source>
        <translation>Die Sockelposition auf dem Boden (x, y und Drehung, mit Höhenschritt auch die Höhe) suchen, von der die meisten Blickpunkte erreichbar sind; ein Rückgängig-Schritt</translation>
    </message>
</context>
<context>
    <name>geocover::gui::ShortcutsDialog</name>
    <message>
        <source>Keyboard Shortcuts</source>
        <translation>Tastenkürzel</translation>
    </message>
    <message>
        <source>Filter</source>
        <translation>Filtern</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>Aktion</translation>
    </message>
    <message>
        <source>Shortcut</source>
        <translation>Tastenkürzel</translation>
    </message>
    <message>
        <source>Description</source>
        <translation>Beschreibung</translation>
    </message>
</context>
<context>
    <name>geocover::gui::SimulationSettingsDialog</name>
    <message>
        <source>Simulation Settings</source>
        <translation>Simulationseinstellungen</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Clearance every robot link and the camera keep from the panel and the floor; nearer is a collision</source>
        <translation>Abstand, den jedes Roboterglied und die Kamera zum Bauteil und zum Boden halten; näher ist eine Kollision</translation>
    </message>
    <message>
        <source>At the base&apos;s height</source>
        <translation>Auf Höhe des Sockels</translation>
    </message>
    <message>
        <source>At a height of</source>
        <translation>Auf der Höhe</translation>
    </message>
    <message>
        <source>No floor</source>
        <translation>Kein Boden</translation>
    </message>
    <message>
        <source>The camera body&apos;s edge along its X, Y and Z (the optical axis), behind the lens</source>
        <translation>Kantenlängen des Kamerakörpers entlang X, Y und Z (der optischen Achse), hinter dem Objektiv</translation>
    </message>
    <message>
        <source>The robot family&apos;s home</source>
        <translation>Grundstellung der Roboterfamilie</translation>
    </message>
    <message>
        <source>These joint angles</source>
        <translation>Diese Achswinkel</translation>
    </message>
    <message>
        <source>Where the program starts and ends (KUKA 0, −90, 90, 0, 45, 0°; ABB 0, 0, 0, 0, 30, 0°)</source>
        <translation>Wo das Programm beginnt und endet (KUKA 0, −90, 90, 0, 45, 0°; ABB 0, 0, 0, 0, 30, 0°)</translation>
    </message>
    <message>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <source>Share of the joints&apos; speed limits the PTP moves use</source>
        <translation>Anteil der Achsgeschwindigkeitsgrenzen, den die PTP-Bewegungen nutzen</translation>
    </message>
    <message>
        <source> °/s²</source>
        <translation> °/s²</translation>
    </message>
    <message>
        <source>Full speed in 0.5 s</source>
        <translation>Volle Geschwindigkeit in 0,5 s</translation>
    </message>
    <message>
        <source>Every joint&apos;s acceleration; the lowest value: each joint reaches its full speed in 0.5 s</source>
        <translation>Beschleunigung jeder Achse; der kleinste Wert: jede Achse erreicht ihre volle Geschwindigkeit in 0,5 s</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Camera trigger at each viewpoint, added to the dwell</source>
        <translation>Kameraauslösung an jedem Blickpunkt, zur Verweilzeit addiert</translation>
    </message>
    <message>
        <source>Clearances below this distance are measured exactly</source>
        <translation>Abstände unter diesem Wert werden genau gemessen</translation>
    </message>
    <message>
        <source>What a configuration change costs when the joint solutions are chosen: high values avoid flips at almost any price</source>
        <translation>Was ein Konfigurationswechsel bei der Wahl der Achslösungen kostet: hohe Werte vermeiden Wechsel fast um jeden Preis</translation>
    </message>
    <message>
        <source>Measure the clearance at every viewpoint</source>
        <translation>Abstand an jedem Blickpunkt messen</translation>
    </message>
    <message>
        <source>Off: only where a shape comes within the watch distance (faster on big panels)</source>
        <translation>Aus: nur wo eine Form näher als der Beobachtungsabstand kommt (schneller bei großen Bauteilen)</translation>
    </message>
    <message>
        <source>Collision margin:</source>
        <translation>Kollisionsabstand:</translation>
    </message>
    <message>
        <source>Floor:</source>
        <translation>Boden:</translation>
    </message>
    <message>
        <source>Camera body X, Y, Z:</source>
        <translation>Kamerakörper X, Y, Z:</translation>
    </message>
    <message>
        <source>Home pose:</source>
        <translation>Grundstellung:</translation>
    </message>
    <message>
        <source>A1–A3:</source>
        <translation>A1–A3:</translation>
    </message>
    <message>
        <source>A4–A6:</source>
        <translation>A4–A6:</translation>
    </message>
    <message>
        <source>Joint speed:</source>
        <translation>Achsgeschwindigkeit:</translation>
    </message>
    <message>
        <source>Joint acceleration:</source>
        <translation>Achsbeschleunigung:</translation>
    </message>
    <message>
        <source>Camera trigger:</source>
        <translation>Kameraauslösung:</translation>
    </message>
    <message>
        <source>Watch distance:</source>
        <translation>Beobachtungsabstand:</translation>
    </message>
    <message>
        <source>Flip penalty:</source>
        <translation>Strafe für Konfigurationswechsel:</translation>
    </message>
</context>
<context>
    <name>geocover::gui::TaskProgress</name>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Stop the running task</source>
        <translation>Die laufende Aufgabe anhalten</translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <source>%1 — cancelling…</source>
        <translation>%1 — wird abgebrochen…</translation>
    </message>
</context>
<context>
    <name>geocover::gui::TimelineWidget</name>
    <message>
        <source>Play</source>
        <translation>Abspielen</translation>
    </message>
    <message>
        <source>◀|</source>
        <translation>◀|</translation>
    </message>
    <message>
        <source>|▶</source>
        <translation>|▶</translation>
    </message>
    <message>
        <source>Play or pause the robot&apos;s program</source>
        <translation>Das Roboterprogramm abspielen oder anhalten</translation>
    </message>
    <message>
        <source>Back to the previous move&apos;s end</source>
        <translation>Zurück zum Ende der vorigen Bewegung</translation>
    </message>
    <message>
        <source>On to the next move&apos;s end</source>
        <translation>Weiter zum Ende der nächsten Bewegung</translation>
    </message>
    <message>
        <source>Time in the program; red where the robot collides</source>
        <translation>Zeit im Programm; rot, wo der Roboter kollidiert</translation>
    </message>
    <message>
        <source>Playback speed, times real time</source>
        <translation>Wiedergabegeschwindigkeit, mal Echtzeit</translation>
    </message>
    <message>
        <source>×%1</source>
        <translation>×%1</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Anhalten</translation>
    </message>
    <message>
        <source>%1 / %2</source>
        <translation>%1 / %2</translation>
    </message>
</context>
<context>
    <name>geocover::gui::TravelDock</name>
    <message>
        <source>home</source>
        <translation>Grundstellung</translation>
    </message>
    <message>
        <source>%1 (%2, %3)</source>
        <translation>%1 (%2, %3)</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>%1 hits %2</source>
        <translation>%1 trifft %2</translation>
    </message>
    <message>
        <source>Simulate</source>
        <translation>Simulieren</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Simulate the robot&apos;s program over the travel path: joint solutions, collisions and cycle time</source>
        <translation>Das Roboterprogramm über den Verfahrweg simulieren: Gelenklösungen, Kollisionen und Taktzeit</translation>
    </message>
    <message>
        <source>From</source>
        <translation>Von</translation>
    </message>
    <message>
        <source>To</source>
        <translation>Nach</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>Clearance (mm)</source>
        <translation>Abstand (mm)</translation>
    </message>
    <message>
        <source>Contact</source>
        <translation>Kontakt</translation>
    </message>
    <message>
        <source>Via (mm)</source>
        <translation>Zwischenpunkt (mm)</translation>
    </message>
    <message>
        <source>Flip</source>
        <translation>Wechsel</translation>
    </message>
    <message>
        <source>Double-click a move to play from its start</source>
        <translation>Doppelklick auf eine Bewegung spielt ab ihrem Anfang ab</translation>
    </message>
    <message>
        <source>Cycle time (s):</source>
        <translation>Taktzeit (s):</translation>
    </message>
    <message>
        <source>Collisions:</source>
        <translation>Kollisionen:</translation>
    </message>
    <message>
        <source>Configuration flips:</source>
        <translation>Konfigurationswechsel:</translation>
    </message>
    <message>
        <source>Smallest clearance (mm):</source>
        <translation>Kleinster Abstand (mm):</translation>
    </message>
    <message>
        <source>Viewpoints passed over:</source>
        <translation>Übergangene Blickpunkte:</translation>
    </message>
    <message>
        <source>Simulation: %1</source>
        <translation>Simulation: %1</translation>
    </message>
    <message>
        <source>Simulating…</source>
        <translation>Simuliere…</translation>
    </message>
    <message>
        <source>Simulated: %1</source>
        <translation>Simuliert: %1</translation>
    </message>
    <message>
        <source>Simulation cancelled</source>
        <translation>Simulation abgebrochen</translation>
    </message>
    <message>
        <source>Not simulated: plan a travel path, choose a robot, then Simulate</source>
        <translation>Nicht simuliert: Verfahrweg planen, Roboter wählen, dann Simulieren</translation>
    </message>
    <message>
        <source>flip</source>
        <translation>Wechsel</translation>
    </message>
    <message>
        <source>the panel placement changed since it was planned</source>
        <translation>die Platzierung des Bauteils hat sich geändert, seit er geplant wurde</translation>
    </message>
    <message>
        <source>it does not visit the saved viewpoints as they are now (moved, or a set shown or hidden)</source>
        <translation>er besucht die gespeicherten Blickpunkte nicht, wie sie jetzt sind (verschoben, oder ein Satz ein- oder ausgeblendet)</translation>
    </message>
    <message>
        <source>The travel path is out of date: %1. Plan it again (Travel → Plan Path) before simulating or exporting.</source>
        <translation>Der Verfahrweg ist veraltet: %1. Planen Sie ihn neu (Verfahrweg → Verfahrweg planen), bevor Sie simulieren oder exportieren.</translation>
    </message>
    <message>
        <source>Settings…</source>
        <translation>Einstellungen…</translation>
    </message>
    <message>
        <source>How the program is simulated: collision margin, floor, camera body, home pose, joint speed, trigger time</source>
        <translation>Wie das Programm simuliert wird: Kollisionsabstand, Boden, Kamerakörper, Grundstellung, Achsgeschwindigkeit, Auslösezeit</translation>
    </message>
    <message>
        <source>Simulation settings: choose a robot first (the Robot dock)</source>
        <translation>Simulationseinstellungen: zuerst einen Roboter wählen (Roboter-Dock)</translation>
    </message>
    <message>
        <source>Change simulation settings</source>
        <translation>Simulationseinstellungen ändern</translation>
    </message>
    <message>
        <source>Simulation settings: %1</source>
        <translation>Simulationseinstellungen: %1</translation>
    </message>
</context>
<context>
    <name>geocover::gui::ViewpointsModel</name>
    <message>
        <source>Set</source>
        <translation>Satz</translation>
    </message>
    <message>
        <source>i</source>
        <translation>i</translation>
    </message>
    <message>
        <source>j</source>
        <translation>j</translation>
    </message>
    <message>
        <source>Nx</source>
        <translation>Nx</translation>
    </message>
    <message>
        <source>Ny</source>
        <translation>Ny</translation>
    </message>
    <message>
        <source>Nz</source>
        <translation>Nz</translation>
    </message>
    <message>
        <source>Preview</source>
        <translation>Vorschau</translation>
    </message>
    <message>
        <source>The point on the panel the camera looks at (world frame, mm)</source>
        <translation>Der Punkt auf dem Bauteil, auf den die Kamera blickt (Weltkoordinaten, mm)</translation>
    </message>
    <message>
        <source>Where the camera stands: the point plus the stand-off along the normal (world frame, mm) — what the robot program moves to</source>
        <translation>Wo die Kamera steht: der Punkt plus der Arbeitsabstand entlang der Normalen (Weltkoordinaten, mm) — was das Roboterprogramm anfährt</translation>
    </message>
    <message>
        <source>The panel&apos;s outward normal at the point (world frame)</source>
        <translation>Die äußere Normale des Bauteils im Punkt (Weltkoordinaten)</translation>
    </message>
    <message>
        <source>Grid position from the set&apos;s start node (0, 0)</source>
        <translation>Gitterposition ab dem Startknoten (0, 0) des Satzes</translation>
    </message>
    <message>
        <source>Point X (mm)</source>
        <translation>Punkt X (mm)</translation>
    </message>
    <message>
        <source>Point Y (mm)</source>
        <translation>Punkt Y (mm)</translation>
    </message>
    <message>
        <source>Point Z (mm)</source>
        <translation>Punkt Z (mm)</translation>
    </message>
    <message>
        <source>Camera X (mm)</source>
        <translation>Kamera X (mm)</translation>
    </message>
    <message>
        <source>Camera Y (mm)</source>
        <translation>Kamera Y (mm)</translation>
    </message>
    <message>
        <source>Camera Z (mm)</source>
        <translation>Kamera Z (mm)</translation>
    </message>
    <message>
        <source>Whether the cell&apos;s robot reaches the viewpoint, or why not (Robot dock, Check Reachability)</source>
        <translation>Ob der Roboter der Zelle den Blickpunkt erreicht, oder warum nicht (Roboter-Fenster, Erreichbarkeit prüfen)</translation>
    </message>
    <message>
        <source>Reach</source>
        <translation>Reichweite</translation>
    </message>
</context>
<context>
    <name>geocover::gui::ZoneEditor</name>
    <message>
        <source>Zone: whole panel</source>
        <translation>Zone: ganzes Bauteil</translation>
    </message>
    <message>
        <source>Invert inspection zone</source>
        <translation>Prüfzone umkehren</translation>
    </message>
    <message>
        <source>Remove box from zone</source>
        <translation>Rechteck aus der Zone entfernen</translation>
    </message>
    <message>
        <source>Add box to zone</source>
        <translation>Rechteck zur Zone hinzufügen</translation>
    </message>
    <message>
        <source>Erase from zone</source>
        <translation>Aus der Zone radieren</translation>
    </message>
    <message>
        <source>Paint zone</source>
        <translation>Zone malen</translation>
    </message>
    <message>
        <source>Remove patch from zone</source>
        <translation>Flächenstück aus der Zone entfernen</translation>
    </message>
    <message>
        <source>Add patch to zone</source>
        <translation>Flächenstück zur Zone hinzufügen</translation>
    </message>
</context>
<context>
    <name>geocover::gui::ZoneTools</name>
    <message>
        <source>Left button on the panel adds to the zone; hold Ctrl to remove. Alt + drag orbits, the middle button pans.</source>
        <translation>Die linke Maustaste auf dem Bauteil fügt zur Zone hinzu, mit gedrückter Strg-Taste wird entfernt. Alt + Ziehen dreht die Ansicht, die mittlere Maustaste verschiebt sie.</translation>
    </message>
    <message>
        <source>&amp;Patch</source>
        <translation>&amp;Flächenstück</translation>
    </message>
    <message>
        <source>&amp;Brush</source>
        <translation>&amp;Pinsel</translation>
    </message>
    <message>
        <source>Bo&amp;x</source>
        <translation>Re&amp;chteck</translation>
    </message>
    <message>
        <source>Click a patch bounded by sharp edges (or drag across several)</source>
        <translation>Ein von scharfen Kanten begrenztes Flächenstück anklicken (oder über mehrere ziehen)</translation>
    </message>
    <message>
        <source>Paint on the surface within the brush radius</source>
        <translation>Auf der Oberfläche innerhalb des Pinselradius malen</translation>
    </message>
    <message>
        <source>Drag a box: the faces seen inside it</source>
        <translation>Ein Rechteck aufziehen: die darin sichtbaren Flächen</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Brush &amp;radius:</source>
        <translation>Pinsel&amp;radius:</translation>
    </message>
    <message>
        <source>&amp;Whole Panel</source>
        <translation>&amp;Ganzes Bauteil</translation>
    </message>
    <message>
        <source>&amp;Default</source>
        <translation>&amp;Standard</translation>
    </message>
    <message>
        <source>The default zone: the outer skin on the inspected side</source>
        <translation>Die Standardzone: die Außenhaut auf der geprüften Seite</translation>
    </message>
    <message>
        <source>&amp;Invert</source>
        <translation>&amp;Umkehren</translation>
    </message>
    <message>
        <source>Zone (edited): %1 m² of %2 m² (%3 %)</source>
        <translation>Zone (bearbeitet): %1 m² von %2 m² (%3 %)</translation>
    </message>
    <message>
        <source>Zone (default): %1 m² of %2 m² (%3 %)</source>
        <translation>Zone (Standard): %1 m² von %2 m² (%3 %)</translation>
    </message>
</context>
</TS>
