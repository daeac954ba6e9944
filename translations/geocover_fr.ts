<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr">
<context>
    <name>BackgroundTask</name>
    <message>
        <source>out of memory while %1</source>
        <translation>mémoire insuffisante pendant : %1</translation>
    </message>
    <message>
        <source>unknown error while %1</source>
        <translation>erreur inconnue pendant : %1</translation>
    </message>
    <message>
        <source>failed while %1</source>
        <translation>échec pendant : %1</translation>
    </message>
</context>
<context>
    <name>GuiOptions</name>
    <message>
        <source>GeoCover: camera viewpoints and robot paths for NDT inspection.</source>
        <translation>GeoCover&#xa0;: points de vue de caméra et trajectoires de robot pour le contrôle non destructif (CND).</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <source>GeoCover projects (*.cppproj)</source>
        <translation>Projets GeoCover (*.cppproj)</translation>
    </message>
    <message>
        <source>%1 is running: export when it is done</source>
        <translation>%1 est en cours : exportez quand ce sera terminé</translation>
    </message>
    <message>
        <source>Simulating the robot program</source>
        <translation>Simulation du programme robot</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>annulé</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation>&amp;Nouveau</translation>
    </message>
    <message>
        <source>Start an empty project</source>
        <translation>Commencer un projet vide</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Ouvrir…</translation>
    </message>
    <message>
        <source>Open a project or a panel file</source>
        <translation>Ouvrir un projet ou un fichier de panneau</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>Ouvrir un fichier &amp;récent</translation>
    </message>
    <message>
        <source>&amp;Import Panel</source>
        <translation>&amp;Importer un panneau</translation>
    </message>
    <message>
        <source>All Supported Formats…</source>
        <translation>Tous les formats pris en charge…</translation>
    </message>
    <message>
        <source>Import a panel mesh or CAD file (STL, OBJ, PLY, STEP…)</source>
        <translation>Importer un maillage de panneau ou un fichier CAO (STL, OBJ, PLY, STEP…)</translation>
    </message>
    <message>
        <source>Import Sa&amp;mple Panel</source>
        <translation>Importer un panneau d&apos;e&amp;xemple</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Enregistrer</translation>
    </message>
    <message>
        <source>Save the project</source>
        <translation>Enregistrer le projet</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Enregistrer &amp;sous…</translation>
    </message>
    <message>
        <source>Save the project under a new name</source>
        <translation>Enregistrer le projet sous un nouveau nom</translation>
    </message>
    <message>
        <source>&amp;Export Program…</source>
        <translation>Exporter le &amp;programme…</translation>
    </message>
    <message>
        <source>Write the robot or machine program of the travel path</source>
        <translation>Écrire le programme robot ou machine de la trajectoire</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <source>Quit GeoCover</source>
        <translation>Quitter GeoCover</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>É&amp;dition</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Annuler</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Rétablir</translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation>&amp;Préférences…</translation>
    </message>
    <message>
        <source>Language, autosave and preview settings</source>
        <translation>Paramètres de langue, d&apos;enregistrement automatique et d&apos;aperçu</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Affichage</translation>
    </message>
    <message>
        <source>&amp;Docks</source>
        <translation>Fe&amp;nêtres ancrables</translation>
    </message>
    <message>
        <source>&amp;Front</source>
        <translation>De &amp;face</translation>
    </message>
    <message>
        <source>Look along +Y</source>
        <translation>Vue selon +Y</translation>
    </message>
    <message>
        <source>&amp;Top</source>
        <translation>De &amp;dessus</translation>
    </message>
    <message>
        <source>Look down −Z</source>
        <translation>Vue vers le bas selon −Z</translation>
    </message>
    <message>
        <source>&amp;Side</source>
        <translation>De cô&amp;té</translation>
    </message>
    <message>
        <source>Look along −X</source>
        <translation>Vue selon −X</translation>
    </message>
    <message>
        <source>&amp;Isometric</source>
        <translation>&amp;Isométrique</translation>
    </message>
    <message>
        <source>Look from +X, −Y, +Z</source>
        <translation>Vue depuis +X, −Y, +Z</translation>
    </message>
    <message>
        <source>Fit to &amp;Panel</source>
        <translation>Ajuster au &amp;panneau</translation>
    </message>
    <message>
        <source>Frame the whole panel</source>
        <translation>Cadrer tout le panneau</translation>
    </message>
    <message>
        <source>&amp;Grid</source>
        <translation>&amp;Grille</translation>
    </message>
    <message>
        <source>Show the floor grid</source>
        <translation>Afficher la grille du sol</translation>
    </message>
    <message>
        <source>&amp;Axes</source>
        <translation>A&amp;xes</translation>
    </message>
    <message>
        <source>Show the X/Y/Z axes</source>
        <translation>Afficher les axes X/Y/Z</translation>
    </message>
    <message>
        <source>F&amp;ootprints</source>
        <translation>&amp;Empreintes</translation>
    </message>
    <message>
        <source>Show the camera footprints on the panel</source>
        <translation>Afficher les empreintes de la caméra sur le panneau</translation>
    </message>
    <message>
        <source>&amp;Cameras</source>
        <translation>&amp;Caméras</translation>
    </message>
    <message>
        <source>Show the camera frusta</source>
        <translation>Afficher les volumes de vision des caméras</translation>
    </message>
    <message>
        <source>G&amp;eodesics</source>
        <translation>Gé&amp;odésiques</translation>
    </message>
    <message>
        <source>Show the geodesics that reached the nodes</source>
        <translation>Afficher les géodésiques ayant atteint les nœuds</translation>
    </message>
    <message>
        <source>Coverage &amp;Heat Map</source>
        <translation>Carte de c&amp;haleur de la couverture</translation>
    </message>
    <message>
        <source>Colour the panel by how many viewpoints see it</source>
        <translation>Colorer le panneau selon le nombre de points de vue qui le voient</translation>
    </message>
    <message>
        <source>&amp;Plan</source>
        <translation>&amp;Planifier</translation>
    </message>
    <message>
        <source>&amp;Pick Start Point</source>
        <translation>&amp;Placer le point de départ</translation>
    </message>
    <message>
        <source>Click on the panel to place the start point (a right click places it at any time)</source>
        <translation>Cliquer sur le panneau pour placer le point de départ (un clic droit le place à tout moment)</translation>
    </message>
    <message>
        <source>&amp;New Start Session</source>
        <translation>&amp;Nouvelle session de départ</translation>
    </message>
    <message>
        <source>Start another set from a new start point</source>
        <translation>Commencer un autre ensemble depuis un nouveau point de départ</translation>
    </message>
    <message>
        <source>&amp;Generate Preview</source>
        <translation>&amp;Générer l&apos;aperçu</translation>
    </message>
    <message>
        <source>Run node insertion from the start point</source>
        <translation>Lancer l&apos;insertion de nœuds depuis le point de départ</translation>
    </message>
    <message>
        <source>&amp;Save Set</source>
        <translation>&amp;Enregistrer l&apos;ensemble</translation>
    </message>
    <message>
        <source>Keep the preview as a saved set</source>
        <translation>Conserver l&apos;aperçu comme ensemble enregistré</translation>
    </message>
    <message>
        <source>pf &amp;+0.05</source>
        <translation>pf &amp;+0,05</translation>
    </message>
    <message>
        <source>Projection factor up: fewer viewpoints, less overlap</source>
        <translation>Augmenter le facteur de projection&#xa0;: moins de points de vue, moins de recouvrement</translation>
    </message>
    <message>
        <source>pf &amp;−0.05</source>
        <translation>pf &amp;−0,05</translation>
    </message>
    <message>
        <source>Projection factor down: more viewpoints, more overlap</source>
        <translation>Diminuer le facteur de projection&#xa0;: plus de points de vue, plus de recouvrement</translation>
    </message>
    <message>
        <source>Stoppage &amp;Criterion</source>
        <translation>&amp;Critère d&apos;arrêt</translation>
    </message>
    <message>
        <source>&amp;Automatic Coverage</source>
        <translation>Couverture &amp;automatique</translation>
    </message>
    <message>
        <source>&amp;Evaluate Coverage</source>
        <translation>É&amp;valuer la couverture</translation>
    </message>
    <message>
        <source>Compute the coverage of the saved sets (heat map)</source>
        <translation>Calculer la couverture des ensembles enregistrés (carte de chaleur)</translation>
    </message>
    <message>
        <source>&amp;Flip Outer Side</source>
        <translation>&amp;Inverser la face extérieure</translation>
    </message>
    <message>
        <source>Inspect the side opposite to the face normals</source>
        <translation>Inspecter la face opposée aux normales des facettes</translation>
    </message>
    <message>
        <source>&amp;Travel</source>
        <translation>&amp;Trajectoire</translation>
    </message>
    <message>
        <source>&amp;Plan Path</source>
        <translation>&amp;Planifier la trajectoire</translation>
    </message>
    <message>
        <source>Order the saved viewpoints and plan the moves</source>
        <translation>Ordonner les points de vue enregistrés et planifier les déplacements</translation>
    </message>
    <message>
        <source>Pla&amp;nner</source>
        <translation>Pla&amp;nificateur</translation>
    </message>
    <message>
        <source>P&amp;ost-Processor</source>
        <translation>P&amp;ost-processeur</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>Aid&amp;e</translation>
    </message>
    <message>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>&amp;Raccourcis clavier</translation>
    </message>
    <message>
        <source>List every shortcut</source>
        <translation>Lister tous les raccourcis</translation>
    </message>
    <message>
        <source>About &amp;Plugins</source>
        <translation>À propos des &amp;modules d&apos;extension</translation>
    </message>
    <message>
        <source>Every plugin found, its state and any error</source>
        <translation>Tous les modules d&apos;extension trouvés, leur état et leurs éventuelles erreurs</translation>
    </message>
    <message>
        <source>&amp;About GeoCover</source>
        <translation>À &amp;propos de GeoCover</translation>
    </message>
    <message>
        <source>Version and licence</source>
        <translation>Version et licence</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>À propos de &amp;Qt</translation>
    </message>
    <message>
        <source>The Qt version in use</source>
        <translation>La version de Qt utilisée</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Fichier</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>Planification</translation>
    </message>
    <message>
        <source>View</source>
        <translation>Affichage</translation>
    </message>
    <message>
        <source>Move panel</source>
        <translation>Déplacer le panneau</translation>
    </message>
    <message>
        <source>Flip inspected side</source>
        <translation>Inverser la face inspectée</translation>
    </message>
    <message>
        <source>Add start session</source>
        <translation>Ajouter une session de départ</translation>
    </message>
    <message>
        <source>Remove start session</source>
        <translation>Supprimer la session de départ</translation>
    </message>
    <message>
        <source>Save set &quot;%1&quot;</source>
        <translation>Enregistrer l&apos;ensemble «&#xa0;%1&#xa0;»</translation>
    </message>
    <message>
        <source>Delete set &quot;%1&quot;</source>
        <translation>Supprimer l&apos;ensemble «&#xa0;%1&#xa0;»</translation>
    </message>
    <message>
        <source>&amp;X-ray Cameras</source>
        <translation>Caméras en t&amp;ransparence</translation>
    </message>
    <message>
        <source>Show the cameras through the panel, also those under it</source>
        <translation>Afficher les caméras à travers le panneau, même celles en dessous</translation>
    </message>
    <message>
        <source>%1 — the key works in the 3-D view</source>
        <translation>%1 — la touche agit dans la vue 3D</translation>
    </message>
    <message>
        <source>Add grids and gap-filling viewpoints until the target share of the coverable zone is seen</source>
        <translation>Ajouter des grilles et des points de vue de comblement jusqu’à voir la part visée de la zone couvrable</translation>
    </message>
    <message>
        <source>F&amp;ill Gaps</source>
        <translation>Co&amp;mbler les lacunes</translation>
    </message>
    <message>
        <source>Add single viewpoints where the saved sets leave the coverable zone unseen, up to the target</source>
        <translation>Ajouter des points de vue isolés là où les ensembles enregistrés laissent la zone couvrable non vue, jusqu’à l’objectif</translation>
    </message>
    <message>
        <source>&amp;Optimise Coverage</source>
        <translation>&amp;Optimiser la couverture</translation>
    </message>
    <message>
        <source>Choose the fewest viewpoints from grid and normal candidates (set cover), with a lower bound</source>
        <translation>Choisir le moins de points de vue parmi les candidats de grille et normaux (couverture d’ensemble), avec une borne inférieure</translation>
    </message>
    <message>
        <source>Edit Inspection &amp;Zone</source>
        <translation>Modifier la &amp;zone d&apos;inspection</translation>
    </message>
    <message>
        <source>Choose the faces that must be seen: patches, brush, box (the Inspection Zone dock)</source>
        <translation>Choisir les faces qui doivent être vues : carreaux, pinceau, rectangle (fenêtre Zone d&apos;inspection)</translation>
    </message>
    <message>
        <source>Export Repor&amp;t…</source>
        <translation>Exporter le rappor&amp;t…</translation>
    </message>
    <message>
        <source>Write the inspection plan report (PDF or HTML)</source>
        <translation>Écrire le rapport du plan d&apos;inspection (PDF ou HTML)</translation>
    </message>
    <message>
        <source>&amp;Simulate Robot</source>
        <translation>&amp;Simuler le robot</translation>
    </message>
    <message>
        <source>Simulate the robot&apos;s program over the travel path: collisions, flips and cycle time (the Travel dock)</source>
        <translation>Simuler le programme du robot sur la trajectoire : collisions, changements de configuration et temps de cycle (fenêtre Trajectoire)</translation>
    </message>
    <message>
        <source>Only &amp;Reachable Viewpoints</source>
        <translation>Uniquement les points de vue a&amp;tteignables</translation>
    </message>
    <message>
        <source>Automatic Coverage, Fill Gaps and Optimise Coverage place only viewpoints the robot cell reaches, collision-free (needs a robot in the Robot dock)</source>
        <translation>Couverture automatique, Combler les lacunes et Optimiser la couverture ne placent que des points de vue que la cellule robot atteint sans collision (il faut un robot dans le dock Robot)</translation>
    </message>
    <message>
        <source>Si&amp;mulation Settings…</source>
        <translation>Réglages de si&amp;mulation…</translation>
    </message>
    <message>
        <source>How the robot&apos;s program is simulated: collision margin, floor, camera body, home pose, joint speed, trigger time</source>
        <translation>Comment le programme du robot est simulé : marge de collision, sol, corps de caméra, position de repos, vitesse des axes, temps de déclenchement</translation>
    </message>
</context>
<context>
    <name>RobotMeshes</name>
    <message>
        <source>link %1: mesh &apos;%2&apos; not found (looked for %3)</source>
        <translation>segment %1&#xa0;: maillage &apos;%2&apos; introuvable (cherché&#xa0;: %3)</translation>
    </message>
    <message>
        <source>link %1: mesh &apos;%2&apos;: only STL meshes are drawn</source>
        <translation>segment %1&#xa0;: maillage &apos;%2&apos;&#xa0;: seuls les maillages STL sont dessinés</translation>
    </message>
    <message>
        <source>link %1: %2</source>
        <translation>segment %1&#xa0;: %2</translation>
    </message>
    <message>
        <source>Robot %1: %2</source>
        <translation>Robot %1&#xa0;: %2</translation>
    </message>
</context>
<context>
    <name>Screenshot</name>
    <message>
        <source>%1: the work did not finish in time</source>
        <translation>%1&#xa0;: le calcul ne s&apos;est pas terminé à temps</translation>
    </message>
    <message>
        <source>no 3-D view (%1): the screenshot shows the placeholder</source>
        <translation>pas de vue 3D (%1)&#xa0;: la capture d&apos;écran montre l&apos;espace réservé</translation>
    </message>
    <message>
        <source>%1: nothing to capture</source>
        <translation>%1&#xa0;: rien à capturer</translation>
    </message>
</context>
<context>
    <name>TravelRunner</name>
    <message>
        <source>travel: there are no visible saved viewpoints to visit</source>
        <translation>trajectoire&#xa0;: aucun point de vue enregistré visible à visiter</translation>
    </message>
    <message numerus="yes">
        <source>export: %n viewpoint(s) no longer lie on the panel (farther than %1 mm from it): delete those sets or plan them again</source>
        <translation>
            <numerusform>export : %n point de vue n&apos;est plus sur le panneau (à plus de %1 mm) : supprimez ces ensembles ou planifiez-les à nouveau</numerusform>
            <numerusform>export : %n points de vue ne sont plus sur le panneau (à plus de %1 mm) : supprimez ces ensembles ou planifiez-les à nouveau</numerusform>
        </translation>
    </message>
    <message>
        <source>export: the robot cell&apos;s program has not been simulated for this travel path</source>
        <translation>export : le programme de la cellule robot n&apos;a pas été simulé pour ce trajet</translation>
    </message>
    <message>
        <source>export: the post-processor&apos;s %1 would override what the robot cell sets (tool = camera mount, work object = from the base, approach = the path&apos;s clearance): set them back to their defaults</source>
        <translation>export : %1 du post-processeur remplacerait ce que fixe la cellule robot (outil = support de caméra, repère objet = d&apos;après la base, approche = dégagement du trajet) : remettez-les à leurs valeurs par défaut</translation>
    </message>
    <message>
        <source>export: the travel path is out of date: %1; plan it again (Travel → Plan Path)</source>
        <translation>export : la trajectoire est périmée : %1 ; planifiez-la à nouveau (Trajectoire → Planifier la trajectoire)</translation>
    </message>
</context>
<context>
    <name>geocover::document::Document</name>
    <message>
        <source>the document was replaced</source>
        <translation>le document a été remplacé</translation>
    </message>
    <message>
        <source>the panel changed</source>
        <translation>le panneau a été modifié</translation>
    </message>
    <message>
        <source>the panel moved</source>
        <translation>le panneau a été déplacé</translation>
    </message>
    <message>
        <source>the inspected side changed</source>
        <translation>la face inspectée a changé</translation>
    </message>
    <message>
        <source>the camera changed</source>
        <translation>la caméra a été modifiée</translation>
    </message>
    <message>
        <source>the planning settings changed</source>
        <translation>les paramètres de planification ont été modifiés</translation>
    </message>
    <message>
        <source>the saved sets changed</source>
        <translation>les ensembles enregistrés ont été modifiés</translation>
    </message>
    <message>
        <source>Replace panel</source>
        <translation>Remplacer le panneau</translation>
    </message>
    <message>
        <source>Import panel</source>
        <translation>Importer le panneau</translation>
    </message>
    <message>
        <source>Re-import panel</source>
        <translation>Réimporter le panneau</translation>
    </message>
    <message>
        <source>Change camera</source>
        <translation>Modifier la caméra</translation>
    </message>
    <message>
        <source>Change planning settings</source>
        <translation>Modifier les paramètres de planification</translation>
    </message>
    <message>
        <source>Move start point</source>
        <translation>Déplacer le point de départ</translation>
    </message>
    <message>
        <source>Rotate start direction</source>
        <translation>Faire pivoter la direction de départ</translation>
    </message>
    <message>
        <source>Change pf</source>
        <translation>Modifier pf</translation>
    </message>
    <message>
        <source>Change criterion</source>
        <translation>Modifier le critère</translation>
    </message>
    <message>
        <source>set %1</source>
        <translation>ensemble %1</translation>
    </message>
    <message>
        <source>Rename set</source>
        <translation>Renommer l&apos;ensemble</translation>
    </message>
    <message>
        <source>Recolour set</source>
        <translation>Changer la couleur de l&apos;ensemble</translation>
    </message>
    <message>
        <source>Show set</source>
        <translation>Afficher l&apos;ensemble</translation>
    </message>
    <message>
        <source>Hide set</source>
        <translation>Masquer l&apos;ensemble</translation>
    </message>
    <message>
        <source>Clear sets</source>
        <translation>Supprimer tous les ensembles</translation>
    </message>
    <message>
        <source>Change travel settings</source>
        <translation>Modifier les paramètres de trajectoire</translation>
    </message>
    <message>
        <source>Change export settings</source>
        <translation>Modifier les paramètres d&apos;export</translation>
    </message>
    <message>
        <source>superseded by a new request</source>
        <translation>remplacé par une nouvelle demande</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>annulé</translation>
    </message>
    <message>
        <source>Automatic coverage</source>
        <translation>Couverture automatique</translation>
    </message>
    <message>
        <source>auto %1</source>
        <translation>auto %1</translation>
    </message>
    <message>
        <source>session %1: this preview is saved already; move or turn the start, or change pf, for a new one</source>
        <translation>session %1 : cet aperçu est déjà enregistré ; déplacez ou tournez le départ, ou changez pf, pour en obtenir un nouveau</translation>
    </message>
    <message>
        <source>session %1: every viewpoint of the preview is in a saved set already</source>
        <translation>session %1 : chaque point de vue de l&apos;aperçu est déjà dans un ensemble enregistré</translation>
    </message>
    <message>
        <source>gap fill</source>
        <translation>comblement</translation>
    </message>
    <message>
        <source>Edit inspection zone</source>
        <translation>Modifier la zone d&apos;inspection</translation>
    </message>
    <message>
        <source>Reset inspection zone</source>
        <translation>Réinitialiser la zone d&apos;inspection</translation>
    </message>
    <message>
        <source>the inspection zone changed</source>
        <translation>la zone d&apos;inspection a changé</translation>
    </message>
    <message>
        <source>the viewpoints changed</source>
        <translation>les points de vue ont changé</translation>
    </message>
    <message>
        <source>Change robot cell</source>
        <translation>Modifier la cellule robot</translation>
    </message>
    <message>
        <source>the robot cell changed</source>
        <translation>la cellule robot a changé</translation>
    </message>
    <message>
        <source>superseded by a new evaluation</source>
        <translation>remplacée par une nouvelle évaluation</translation>
    </message>
    <message>
        <source>the sets, the panel or the camera changed</source>
        <translation>les ensembles, le panneau ou la caméra ont changé</translation>
    </message>
    <message>
        <source>Place robot automatically</source>
        <translation>Placer le robot automatiquement</translation>
    </message>
    <message>
        <source>robot placed at x %1, y %2 mm, yaw %3°: </source>
        <translation>robot placé en x %1, y %2 mm, lacet %3° : </translation>
    </message>
    <message>
        <source>%1 of %2 viewpoints reachable</source>
        <translation>%1 points de vue sur %2 atteignables</translation>
    </message>
    <message>
        <source>what was simulated changed</source>
        <translation>ce qui a été simulé a changé</translation>
    </message>
    <message>
        <source>cycle time %1 s, %2 collision(s), %3 flip(s)</source>
        <translation>temps de cycle %1 s, %2 collision(s), %3 changement(s) de configuration</translation>
    </message>
    <message>
        <source>robot placed at x %1, y %2, height %3 mm, yaw %4°: </source>
        <translation>robot placé en x %1, y %2, hauteur %3 mm, lacet %4° : </translation>
    </message>
</context>
<context>
    <name>geocover::gui::AboutPluginsDialog</name>
    <message>
        <source>About Plugins</source>
        <translation>À propos des modules d&apos;extension</translation>
    </message>
    <message>
        <source>Id</source>
        <translation>Identifiant</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nom</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Type</translation>
    </message>
    <message>
        <source>Version</source>
        <translation>Version</translation>
    </message>
    <message>
        <source>State</source>
        <translation>État</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Erreur</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Fichier</translation>
    </message>
    <message numerus="yes">
        <source>%n plugin(s) loaded.</source>
        <translation>
            <numerusform>%n module d&apos;extension chargé.</numerusform>
            <numerusform>%n modules d&apos;extension chargés.</numerusform>
        </translation>
    </message>
    <message>
        <source>Plugins: %1 loaded, %2 not loaded.</source>
        <translation>Modules d&apos;extension&#xa0;: %1 chargé(s), %2 non chargé(s).</translation>
    </message>
    <message>
        <source>Searched: %1</source>
        <translation>Dossiers parcourus&#xa0;: %1</translation>
    </message>
</context>
<context>
    <name>geocover::gui::CoverageRegionsView</name>
    <message>
        <source>Region</source>
        <translation>Région</translation>
    </message>
    <message>
        <source>Area (cm²)</source>
        <translation>Aire (cm²)</translation>
    </message>
    <message>
        <source>Centroid X, Y, Z (mm)</source>
        <translation>Centroïde X, Y, Z (mm)</translation>
    </message>
    <message>
        <source>Click a region to fly the view there</source>
        <translation>Cliquer sur une région pour y amener la vue</translation>
    </message>
    <message numerus="yes">
        <source>Uncovered (%n)</source>
        <translation>
            <numerusform>Non couverte (%n)</numerusform>
            <numerusform>Non couvertes (%n)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Uncoverable (%n)</source>
        <translation>
            <numerusform>Non couvrable (%n)</numerusform>
            <numerusform>Non couvrables (%n)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>geocover::gui::DocumentBinder</name>
    <message>
        <source>travel plan</source>
        <translation>plan de trajectoire</translation>
    </message>
</context>
<context>
    <name>geocover::gui::HeatmapLegend</name>
    <message>
        <source>covered ×1</source>
        <translation>couvert ×1</translation>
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
        <translation>non couvert</translation>
    </message>
    <message>
        <source>uncoverable</source>
        <translation>non couvrable</translation>
    </message>
    <message>
        <source>outside the zone</source>
        <translation>hors zone</translation>
    </message>
    <message>
        <source>zone %1 % covered · coverable part %2 % · uncoverable %3 cm²</source>
        <translation>zone couverte à %1 % · partie couvrable %2 % · non couvrable %3 cm²</translation>
    </message>
</context>
<context>
    <name>geocover::gui::MainWindow</name>
    <message>
        <source>Plugin %1 not loaded: %2</source>
        <translation>Module d&apos;extension %1 non chargé&#xa0;: %2</translation>
    </message>
    <message>
        <source>No 3-D view: %1</source>
        <translation>Pas de vue 3D&#xa0;: %1</translation>
    </message>
    <message>
        <source>Project</source>
        <translation>Projet</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Paramètres</translation>
    </message>
    <message>
        <source>Viewpoints</source>
        <translation>Points de vue</translation>
    </message>
    <message>
        <source>&lt;empty project&gt;</source>
        <translation>&lt;projet vide&gt;</translation>
    </message>
    <message>
        <source>History</source>
        <translation>Historique</translation>
    </message>
    <message>
        <source>Messages</source>
        <translation>Messages</translation>
    </message>
    <message>
        <source>Panel point under the cursor</source>
        <translation>Point du panneau sous le curseur</translation>
    </message>
    <message>
        <source>Viewpoints in the preview and in the saved sets</source>
        <translation>Points de vue de l&apos;aperçu et des ensembles enregistrés</translation>
    </message>
    <message>
        <source>Coverage of the saved sets at the last evaluation</source>
        <translation>Couverture des ensembles enregistrés lors de la dernière évaluation</translation>
    </message>
    <message>
        <source>Unit of all lengths (the panel was converted to it on import)</source>
        <translation>Unité des longueurs (le panneau a été converti dans cette unité à l&apos;importation)</translation>
    </message>
    <message>
        <source>X %1  Y %2  Z %3 mm</source>
        <translation>X %1  Y %2  Z %3 mm</translation>
    </message>
    <message>
        <source>Preview: %1</source>
        <translation>Aperçu&#xa0;: %1</translation>
    </message>
    <message>
        <source>Preview %1 · saved %2 in %3 sets</source>
        <translation>Aperçu %1 · enregistrés %2 (ensembles&#xa0;: %3)</translation>
    </message>
    <message>
        <source>Coverage %1 %</source>
        <translation>Couverture %1&#xa0;%</translation>
    </message>
    <message>
        <source>Coverage —</source>
        <translation>Couverture —</translation>
    </message>
    <message>
        <source>Units: mm</source>
        <translation>Unité&#xa0;: mm</translation>
    </message>
    <message>
        <source>Units: mm (imported from %1)</source>
        <translation>Unité&#xa0;: mm (convertie depuis %1)</translation>
    </message>
    <message>
        <source>%1 files (%2)</source>
        <translation>Fichiers %1 (%2)</translation>
    </message>
    <message>
        <source>%1…</source>
        <translation>%1…</translation>
    </message>
    <message>
        <source>Import a %1 panel</source>
        <translation>Importer un panneau %1</translation>
    </message>
    <message>
        <source>Panels (%1)</source>
        <translation>Panneaux (%1)</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Sans titre</translation>
    </message>
    <message>
        <source>%1[*] — GeoCover</source>
        <translation>%1[*] — GeoCover</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Modifications non enregistrées</translation>
    </message>
    <message>
        <source>The project has unsaved changes. Save them before closing it?</source>
        <translation>Le projet contient des modifications non enregistrées. Les enregistrer avant de le fermer&#xa0;?</translation>
    </message>
    <message>
        <source>Open Project or Panel</source>
        <translation>Ouvrir un projet ou un panneau</translation>
    </message>
    <message>
        <source>All files (*)</source>
        <translation>Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>Import Panel</source>
        <translation>Importer un panneau</translation>
    </message>
    <message>
        <source>Opening project</source>
        <translation>Ouverture du projet</translation>
    </message>
    <message>
        <source>Importing panel</source>
        <translation>Importation du panneau</translation>
    </message>
    <message>
        <source>Building sample panel</source>
        <translation>Construction du panneau d&apos;exemple</translation>
    </message>
    <message>
        <source>Loading cancelled</source>
        <translation>Chargement annulé</translation>
    </message>
    <message>
        <source>Cannot open</source>
        <translation>Impossible d&apos;ouvrir</translation>
    </message>
    <message>
        <source>Imported %1: %2 triangles</source>
        <translation>%1 importé&#xa0;: %2 triangles</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>%1 ouvert</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 enregistré</translation>
    </message>
    <message>
        <source>Cannot save</source>
        <translation>Impossible d&apos;enregistrer</translation>
    </message>
    <message>
        <source>Save Project As</source>
        <translation>Enregistrer le projet sous</translation>
    </message>
    <message>
        <source>travel plan</source>
        <translation>plan de trajectoire</translation>
    </message>
    <message>
        <source>Export Program (%1)</source>
        <translation>Exporter le programme (%1)</translation>
    </message>
    <message>
        <source>%1 programs (*.%2)</source>
        <translation>Programmes %1 (*.%2)</translation>
    </message>
    <message>
        <source>Exported %1 file(s): %2</source>
        <translation>%1 fichier(s) exporté(s)&#xa0;: %2</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>%1 exporté</translation>
    </message>
    <message>
        <source>Cannot export</source>
        <translation>Impossible d&apos;exporter</translation>
    </message>
    <message>
        <source>The new language applies when GeoCover is started again</source>
        <translation>La nouvelle langue prendra effet au prochain démarrage de GeoCover</translation>
    </message>
    <message>
        <source>Recover unsaved work</source>
        <translation>Récupérer le travail non enregistré</translation>
    </message>
    <message>
        <source>GeoCover found unsaved work from %1. Recover it?</source>
        <translation>GeoCover a trouvé du travail non enregistré datant du %1. Le récupérer&#xa0;?</translation>
    </message>
    <message>
        <source>Cannot recover</source>
        <translation>Récupération impossible</translation>
    </message>
    <message>
        <source>Click on the panel to place the start point</source>
        <translation>Cliquez sur le panneau pour placer le point de départ</translation>
    </message>
    <message>
        <source>New start session: right-click the panel to place it</source>
        <translation>Nouvelle session de départ&#xa0;: cliquez avec le bouton droit sur le panneau pour placer son point de départ</translation>
    </message>
    <message>
        <source>About GeoCover</source>
        <translation>À propos de GeoCover</translation>
    </message>
    <message>
        <source>&lt;h3&gt;GeoCover %1&lt;/h3&gt;&lt;p&gt;Camera viewpoints and robot paths for the non-destructive inspection of curved panels, after Chatterjee and Issac (Applied Sciences, 2024), with straightest geodesics on the triangle mesh.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;GeoCover %1&lt;/h3&gt;&lt;p&gt;Points de vue de caméra et trajectoires de robot pour le contrôle non destructif de panneaux courbes, d&apos;après Chatterjee et Issac (Applied Sciences, 2024), avec les géodésiques les plus droites sur le maillage triangulaire.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Place a start point first: right-click on the panel</source>
        <translation>Placez d&apos;abord un point de départ&#xa0;: clic droit sur le panneau</translation>
    </message>
    <message>
        <source>Automatic coverage</source>
        <translation>Couverture automatique</translation>
    </message>
    <message>
        <source>No criterion plugin is loaded</source>
        <translation>Aucun module d&apos;extension de critère n&apos;est chargé</translation>
    </message>
    <message>
        <source>Evaluating coverage</source>
        <translation>Évaluation de la couverture</translation>
    </message>
    <message>
        <source>Coverage evaluation cancelled</source>
        <translation>Évaluation de la couverture annulée</translation>
    </message>
    <message>
        <source>Coverage %1 %, mean overlap %2, %3 uncovered regions</source>
        <translation>Couverture %1&#xa0;%, recouvrement moyen %2, zones non couvertes&#xa0;: %3</translation>
    </message>
    <message>
        <source>Travel path (%1): %2 viewpoints, %3 mm, %4 s</source>
        <translation>Trajectoire (%1)&#xa0;: %2 points de vue, %3 mm, %4 s</translation>
    </message>
    <message>
        <source>%1 link(s) of the travel path still cross the panel</source>
        <translation>Liaisons de la trajectoire qui traversent encore le panneau&#xa0;: %1</translation>
    </message>
    <message>
        <source>Travel</source>
        <translation>Trajectoire</translation>
    </message>
    <message>
        <source>%1 works in the 3-D view: click the view first</source>
        <translation>%1 agit dans la vue 3D : cliquez d&apos;abord dans la vue</translation>
    </message>
    <message>
        <source>Other Formats</source>
        <translation>Autres formats</translation>
    </message>
    <message numerus="yes">
        <source>The project has %n saved set(s) with %1 viewpoints on the current panel.

Keep them: each viewpoint is moved onto the new panel; those farther than %2 mm from it are dropped.
Start over: the saved sets are deleted.

Either can be undone.</source>
        <translation>
            <numerusform>Le projet a %n ensemble enregistré avec %1 points de vue sur le panneau actuel.

Les conserver : chaque point de vue est déplacé sur le nouveau panneau ; ceux à plus de %2 mm de celui-ci sont abandonnés.
Recommencer : les ensembles enregistrés sont supprimés.

Dans les deux cas, l&apos;opération peut être annulée.</numerusform>
            <numerusform>Le projet a %n ensembles enregistrés avec %1 points de vue sur le panneau actuel.

Les conserver : chaque point de vue est déplacé sur le nouveau panneau ; ceux à plus de %2 mm de celui-ci sont abandonnés.
Recommencer : les ensembles enregistrés sont supprimés.

Dans les deux cas, l&apos;opération peut être annulée.</numerusform>
        </translation>
    </message>
    <message>
        <source>Keep Sets</source>
        <translation>Conserver les ensembles</translation>
    </message>
    <message>
        <source>Start Over</source>
        <translation>Recommencer</translation>
    </message>
    <message>
        <source>Import cancelled: the panel was not replaced</source>
        <translation>Importation annulée : le panneau n&apos;a pas été remplacé</translation>
    </message>
    <message>
        <source>Saved sets moved onto the new panel: %1 viewpoints kept, %2 dropped (farther than %3 mm), %4 set(s) left empty and deleted</source>
        <translation>Ensembles enregistrés déplacés sur le nouveau panneau : %1 points de vue conservés, %2 abandonnés (à plus de %3 mm), %4 ensemble(s) vide(s) supprimé(s)</translation>
    </message>
    <message>
        <source>Orbit</source>
        <translation>Orbiter</translation>
    </message>
    <message>
        <source>Left drag</source>
        <translation>Glisser avec le bouton gauche</translation>
    </message>
    <message>
        <source>Pan</source>
        <translation>Déplacer</translation>
    </message>
    <message>
        <source>Middle drag, or Shift + left drag</source>
        <translation>Glisser avec le bouton du milieu, ou Maj + bouton gauche</translation>
    </message>
    <message>
        <source>Zoom at the cursor</source>
        <translation>Zoomer au curseur</translation>
    </message>
    <message>
        <source>Wheel</source>
        <translation>Molette</translation>
    </message>
    <message>
        <source>Place the start point</source>
        <translation>Placer le point de départ</translation>
    </message>
    <message>
        <source>Right click on the panel</source>
        <translation>Clic droit sur le panneau</translation>
    </message>
    <message>
        <source>Turn the start direction 5°</source>
        <translation>Tourner la direction de départ de 5°</translation>
    </message>
    <message>
        <source>Wheel with the right button held</source>
        <translation>Molette en maintenant le bouton droit</translation>
    </message>
    <message>
        <source>Select a camera (and its row)</source>
        <translation>Sélectionner une caméra (et sa ligne)</translation>
    </message>
    <message>
        <source>Left click on it</source>
        <translation>Clic gauche dessus</translation>
    </message>
    <message>
        <source>Single-key shortcuts (P, G, H, F, 0–3, +, −)</source>
        <translation>Raccourcis d&apos;une touche (P, G, H, F, 0–3, +, −)</translation>
    </message>
    <message>
        <source>Work while the 3-D view has the focus: click it first</source>
        <translation>Agissent quand la vue 3D a le focus : cliquez d&apos;abord dedans</translation>
    </message>
    <message>
        <source>Mouse in the 3-D view</source>
        <translation>Souris dans la vue 3D</translation>
    </message>
    <message>
        <source>to </source>
        <translation>jusqu&apos;à </translation>
    </message>
    <message>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <source>Plan path</source>
        <translation>Planifier le trajet</translation>
    </message>
    <message>
        <source>Coverage planning: %1 sets added, %2 % of the coverable zone seen, %3 % of the zone (%4)</source>
        <translation>Planification de couverture : %1 ensembles ajoutés, %2 % de la zone couvrable vue, %3 % de la zone (%4)</translation>
    </message>
    <message>
        <source>Coverage planning stopped: %1</source>
        <translation>Planification de couverture arrêtée : %1</translation>
    </message>
    <message>
        <source>Optimiser: no plan from its candidates needs fewer than %1 viewpoints (LP lower bound)</source>
        <translation>Optimiseur : aucun plan issu de ses candidats ne demande moins de %1 points de vue (borne inférieure PL)</translation>
    </message>
    <message>
        <source>Automatic Coverage, Fill Gaps and Optimise Coverage plan until this much of the coverable zone is seen</source>
        <translation>Couverture automatique, Combler les lacunes et Optimiser la couverture planifient jusqu’à voir cette part de la zone couvrable</translation>
    </message>
    <message>
        <source>Filling gaps</source>
        <translation>Comblement des lacunes</translation>
    </message>
    <message>
        <source>Optimising coverage</source>
        <translation>Optimisation de la couverture</translation>
    </message>
    <message>
        <source>Coverage Regions</source>
        <translation>Régions de couverture</translation>
    </message>
    <message>
        <source>Inspection Zone</source>
        <translation>Zone d&apos;inspection</translation>
    </message>
    <message>
        <source>Inspection zone: %1</source>
        <translation>Zone d&apos;inspection : %1</translation>
    </message>
    <message>
        <source>Export Report</source>
        <translation>Exporter le rapport</translation>
    </message>
    <message>
        <source>PDF report (*.pdf);;HTML report (*.html)</source>
        <translation>Rapport PDF (*.pdf);;Rapport HTML (*.html)</translation>
    </message>
    <message>
        <source>Cannot export the report</source>
        <translation>Impossible d&apos;exporter le rapport</translation>
    </message>
    <message>
        <source>Report written: %1</source>
        <translation>Rapport écrit : %1</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Robot</translation>
    </message>
    <message>
        <source>Coverage: %1</source>
        <translation>Couverture : %1</translation>
    </message>
    <message>
        <source>The robot program was not simulated: %1</source>
        <translation>Le programme robot n&apos;a pas été simulé : %1</translation>
    </message>
    <message>
        <source>The robot cannot run this program as it is: %1 unreachable viewpoint(s), %2 colliding move(s) (%3). Export it anyway, without the configuration of those viewpoints?</source>
        <translation>Le robot ne peut pas exécuter ce programme tel quel : %1 point(s) de vue inaccessible(s), %2 mouvement(s) en collision (%3). L&apos;exporter quand même, sans la configuration de ces points de vue ?</translation>
    </message>
    <message>
        <source>Export Program</source>
        <translation>Exporter le programme</translation>
    </message>
    <message>
        <source>Export Anyway</source>
        <translation>Exporter quand même</translation>
    </message>
    <message>
        <source>Exported anyway: %1</source>
        <translation>Exporté quand même : %1</translation>
    </message>
    <message>
        <source>%1 % of the coverable zone</source>
        <translation>%1 % de la zone couvrable</translation>
    </message>
    <message>
        <source>Automatic Coverage: %1</source>
        <translation>Couverture automatique : %1</translation>
    </message>
    <message>
        <source>Reachable viewpoints only: %1 % of the coverable zone is out of the robot&apos;s reach; %2 % of the reachable part seen</source>
        <translation>Points de vue atteignables uniquement : %1 % de la zone couvrable est hors de portée du robot ; %2 % de la partie atteignable vue</translation>
    </message>
    <message>
        <source>%1, reachable viewpoints only</source>
        <translation>%1, points de vue atteignables uniquement</translation>
    </message>
    <message>
        <source>Export Program: the travel path was out of date (%1); planned it again</source>
        <translation>Exporter le programme : la trajectoire n&apos;était plus à jour (%1) ; replanifiée</translation>
    </message>
</context>
<context>
    <name>geocover::gui::MessageLog</name>
    <message>
        <source>Time</source>
        <translation>Heure</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Message</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Effacer</translation>
    </message>
</context>
<context>
    <name>geocover::gui::PanelLoader</name>
    <message>
        <source>Importing %1</source>
        <translation>Importation de %1</translation>
    </message>
    <message>
        <source>Building the %1 panel</source>
        <translation>Construction du panneau %1</translation>
    </message>
    <message>
        <source>Opening %1</source>
        <translation>Ouverture de %1</translation>
    </message>
    <message>
        <source>Importing %1: %2 %</source>
        <translation>Import de %1 : %2 %</translation>
    </message>
    <message>
        <source>loading %1</source>
        <translation>chargement de %1</translation>
    </message>
    <message>
        <source>building the %1 panel</source>
        <translation>construction du panneau %1</translation>
    </message>
    <message>
        <source>opening %1</source>
        <translation>ouverture de %1</translation>
    </message>
</context>
<context>
    <name>geocover::gui::ParameterForm</name>
    <message>
        <source>No parameters.</source>
        <translation>Aucun paramètre.</translation>
    </message>
</context>
<context>
    <name>geocover::gui::ParametersPanel</name>
    <message>
        <source>Camera</source>
        <translation>Caméra</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Image width in pixels</source>
        <translation>Largeur de l&apos;image en pixels</translation>
    </message>
    <message>
        <source>Image height in pixels</source>
        <translation>Hauteur de l&apos;image en pixels</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source>Vertical field of view</source>
        <translation>Champ de vision vertical</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Stand-off d0: distance from the surface along the normal</source>
        <translation>Distance de travail d0&#xa0;: distance à la surface le long de la normale</translation>
    </message>
    <message>
        <source>A fold sharper than this ends a geodesic (sharp edges bound the grid)</source>
        <translation>Un pli plus marqué que cet angle arrête une géodésique (les arêtes vives bornent la grille)</translation>
    </message>
    <message>
        <source>Width</source>
        <translation>Largeur</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>Hauteur</translation>
    </message>
    <message>
        <source>Vertical FOV</source>
        <translation>Champ de vision vertical</translation>
    </message>
    <message>
        <source>Stand-off d0</source>
        <translation>Distance de travail d0</translation>
    </message>
    <message>
        <source>Search angle</source>
        <translation>Angle de recherche</translation>
    </message>
    <message>
        <source>Start session</source>
        <translation>Session de départ</translation>
    </message>
    <message>
        <source>Projection factor pf: above 1 leaves gaps between footprints, below 1 overlaps them</source>
        <translation>Facteur de projection pf&#xa0;: au-dessus de 1, les empreintes laissent des vides entre elles&#xa0;; en dessous de 1, elles se recouvrent</translation>
    </message>
    <message>
        <source>Start direction, turned about the normal (right button + wheel)</source>
        <translation>Direction de départ, tournée autour de la normale (bouton droit + molette)</translation>
    </message>
    <message>
        <source>Stoppage criterion: when node insertion stops growing the grid</source>
        <translation>Critère d&apos;arrêt&#xa0;: quand l&apos;insertion de nœuds cesse d&apos;étendre la grille</translation>
    </message>
    <message>
        <source>Projection factor</source>
        <translation>Facteur de projection</translation>
    </message>
    <message>
        <source>Start angle</source>
        <translation>Angle de départ</translation>
    </message>
    <message>
        <source>Criterion</source>
        <translation>Critère</translation>
    </message>
</context>
<context>
    <name>geocover::gui::PreferencesDialog</name>
    <message>
        <source>Preferences</source>
        <translation>Préférences</translation>
    </message>
    <message>
        <source>System default</source>
        <translation>Langue du système</translation>
    </message>
    <message>
        <source>A change of language applies after a restart.</source>
        <translation>Un changement de langue prend effet après un redémarrage.</translation>
    </message>
    <message>
        <source>Off</source>
        <translation>Désactivé</translation>
    </message>
    <message>
        <source> min</source>
        <translation> min</translation>
    </message>
    <message>
        <source>Compute the preview after every change</source>
        <translation>Calculer l&apos;aperçu après chaque modification</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Length of the start direction line drawn on the panel</source>
        <translation>Longueur de la ligne de direction de départ tracée sur le panneau</translation>
    </message>
    <message>
        <source>Language:</source>
        <translation>Langue&#xa0;:</translation>
    </message>
    <message>
        <source>Autosave every:</source>
        <translation>Enregistrement automatique toutes les&#xa0;:</translation>
    </message>
    <message>
        <source>Preview:</source>
        <translation>Aperçu&#xa0;:</translation>
    </message>
    <message>
        <source>Start line length:</source>
        <translation>Longueur de la ligne de départ&#xa0;:</translation>
    </message>
    <message>
        <source>Draw every saved set in the paper&apos;s yellow</source>
        <translation>Dessiner chaque ensemble enregistré dans le jaune de l&apos;article</translation>
    </message>
    <message>
        <source>Off: each saved set in its own colour, as in the Project tree</source>
        <translation>Désactivé : chaque ensemble enregistré dans sa propre couleur, comme dans l&apos;arbre du projet</translation>
    </message>
    <message>
        <source>Saved sets:</source>
        <translation>Ensembles enregistrés :</translation>
    </message>
    <message>
        <source>None: the robot library only</source>
        <translation>Aucun : la bibliothèque de robots seule</translation>
    </message>
    <message>
        <source>A folder of your own robot URDF files, offered in the Robot dock beside the robot library</source>
        <translation>Un dossier de vos propres fichiers URDF de robots, proposés dans le fenêtre Robot à côté de la bibliothèque</translation>
    </message>
    <message>
        <source>Robots folder:</source>
        <translation>Dossier des robots :</translation>
    </message>
</context>
<context>
    <name>geocover::gui::ProjectTree</name>
    <message>
        <source>Panel</source>
        <translation>Panneau</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>Sessions</translation>
    </message>
    <message>
        <source>Saved sets</source>
        <translation>Ensembles enregistrés</translation>
    </message>
    <message>
        <source>Travel plan</source>
        <translation>Plan de trajectoire</translation>
    </message>
    <message>
        <source>Rename…</source>
        <translation>Renommer…</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Supprimer</translation>
    </message>
    <message>
        <source>none</source>
        <translation>aucun</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Fichier</translation>
    </message>
    <message>
        <source>Triangles</source>
        <translation>Triangles</translation>
    </message>
    <message>
        <source>Units</source>
        <translation>Unité</translation>
    </message>
    <message>
        <source>Planner</source>
        <translation>Planificateur</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>Points</translation>
    </message>
    <message>
        <source>Length</source>
        <translation>Longueur</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>Cycle time</source>
        <translation>Temps de cycle</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>not planned</source>
        <translation>non planifié</translation>
    </message>
    <message>
        <source>no criterion</source>
        <translation>aucun critère</translation>
    </message>
    <message>
        <source>Session %1 — pf %2, %3</source>
        <translation>Session %1 — pf %2&#xa0;; %3</translation>
    </message>
    <message>
        <source>start %1, %2, %3 mm</source>
        <translation>départ %1&#xa0;; %2&#xa0;; %3 mm</translation>
    </message>
    <message>
        <source>no start point</source>
        <translation>aucun point de départ</translation>
    </message>
    <message>
        <source>Start angle %1°</source>
        <translation>Angle de départ %1°</translation>
    </message>
    <message numerus="yes">
        <source>%n viewpoint(s)</source>
        <translation>
            <numerusform>%n point de vue</numerusform>
            <numerusform>%n points de vue</numerusform>
        </translation>
    </message>
    <message>
        <source>pf %1, %2</source>
        <translation>pf %1&#xa0;; %2</translation>
    </message>
    <message>
        <source>Set Colour</source>
        <translation>Couleur de l&apos;ensemble</translation>
    </message>
    <message>
        <source>Colour…</source>
        <translation>Couleur…</translation>
    </message>
</context>
<context>
    <name>geocover::gui::ReachText</name>
    <message>
        <source>reachable</source>
        <translation>atteignable</translation>
    </message>
    <message>
        <source>singular</source>
        <translation>singulier</translation>
    </message>
    <message>
        <source>joint limits</source>
        <translation>limites articulaires</translation>
    </message>
    <message>
        <source>out of reach</source>
        <translation>hors de portée</translation>
    </message>
    <message>
        <source>Reachable within the joint limits, away from singularities.</source>
        <translation>Atteignable dans les limites articulaires, loin des singularités.</translation>
    </message>
    <message>
        <source>Singular: every solution within the limits is too close to a singularity.</source>
        <translation>Singulier : toute solution dans les limites est trop proche d’une singularité.</translation>
    </message>
    <message>
        <source>Joint limits: the pose has solutions, none inside the limits and margin.</source>
        <translation>Limites articulaires : la pose a des solutions, aucune dans les limites et la marge.</translation>
    </message>
    <message>
        <source>Out of reach: no joint solution reaches this pose.</source>
        <translation>Hors de portée : aucune solution articulaire n’atteint cette pose.</translation>
    </message>
    <message>
        <source>shoulder %1, elbow %2, wrist %3</source>
        <translation>épaule %1, coude %2, poignet %3</translation>
    </message>
    <message>
        <source>back</source>
        <translation>arrière</translation>
    </message>
    <message>
        <source>front</source>
        <translation>avant</translation>
    </message>
    <message>
        <source>down</source>
        <translation>bas</translation>
    </message>
    <message>
        <source>up</source>
        <translation>haut</translation>
    </message>
    <message>
        <source>flipped</source>
        <translation>retourné</translation>
    </message>
    <message>
        <source>not flipped</source>
        <translation>non retourné</translation>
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
        <translation>Articulations (°) : %1</translation>
    </message>
    <message>
        <source>Configuration: %1</source>
        <translation>Configuration : %1</translation>
    </message>
    <message>
        <source>Camera roll: %1°</source>
        <translation>Rotation de la caméra : %1°</translation>
    </message>
    <message>
        <source>Score: %1 (limit margin %2°, wrist %3°, manipulability %4)</source>
        <translation>Score : %1 (marge aux limites %2°, poignet %3°, manipulabilité %4)</translation>
    </message>
</context>
<context>
    <name>geocover::gui::RecentFiles</name>
    <message>
        <source>No recent files</source>
        <translation>Aucun fichier récent</translation>
    </message>
    <message>
        <source>Clear Menu</source>
        <translation>Effacer la liste</translation>
    </message>
</context>
<context>
    <name>geocover::gui::ReportExporter</name>
    <message>
        <source>Another task is running; export the report when it has finished.</source>
        <translation>Une autre tâche est en cours ; exportez le rapport lorsqu&apos;elle sera terminée.</translation>
    </message>
    <message>
        <source>There is nothing to report yet: the project has no saved viewpoints.</source>
        <translation>Rien à signaler pour l&apos;instant : le projet n&apos;a aucun point de vue enregistré.</translation>
    </message>
    <message>
        <source>Writing the report</source>
        <translation>Écriture du rapport</translation>
    </message>
    <message>
        <source>writing the report</source>
        <translation>écriture du rapport</translation>
    </message>
</context>
<context>
    <name>geocover::gui::RobotDock</name>
    <message>
        <source>Also turned 180° about the optical axis</source>
        <translation>Aussi tourné de 180° autour de l’axe optique</translation>
    </message>
    <message>
        <source>Check Reachability</source>
        <translation>Vérifier l’atteignabilité</translation>
    </message>
    <message>
        <source>Place Robot Automatically</source>
        <translation>Placer le robot automatiquement</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>The robot of the cell: the robot library (and the robots folder of Preferences), or a URDF file</source>
        <translation>Le robot de la cellule : de la bibliothèque de robots (et du dossier des robots des préférences), ou un fichier URDF</translation>
    </message>
    <message>
        <source>URDF…</source>
        <translation>URDF…</translation>
    </message>
    <message>
        <source>Use a robot from a URDF file</source>
        <translation>Utiliser un robot d’un fichier URDF</translation>
    </message>
    <message>
        <source>Automatic</source>
        <translation>Automatique</translation>
    </message>
    <message>
        <source>Inverse kinematics: automatic takes opw (closed form) where it applies, else kdl (numeric)</source>
        <translation>Cinématique inverse : automatique prend opw (forme close) là où il s’applique, sinon kdl (numérique)</translation>
    </message>
    <message>
        <source>Robot:</source>
        <translation>Robot :</translation>
    </message>
    <message>
        <source>Solver:</source>
        <translation>Solveur :</translation>
    </message>
    <message>
        <source>Base in the world, camera on the flange</source>
        <translation>Base dans le monde, caméra sur la bride</translation>
    </message>
    <message>
        <source>Base</source>
        <translation>Base</translation>
    </message>
    <message>
        <source>Camera mount</source>
        <translation>Montage de la caméra</translation>
    </message>
    <message>
        <source>x, y, z (mm) and A, B, C (degrees) with R = Rz(A)·Ry(B)·Rx(C); the mount is the camera frame in tool0</source>
        <translation>x, y, z (mm) et A, B, C (degrés) avec R = Rz(A)·Ry(B)·Rx(C) ; le montage est le repère caméra dans tool0</translation>
    </message>
    <message>
        <source>The footprint is symmetric: the robot may hold the camera either way</source>
        <translation>L’empreinte est symétrique : le robot peut tenir la caméra dans les deux sens</translation>
    </message>
    <message>
        <source>Every joint stays this far inside its limits</source>
        <translation>Chaque articulation reste à cette distance de ses limites</translation>
    </message>
    <message>
        <source>Joints 4 and 6 closer to parallel than this are singular</source>
        <translation>Les articulations 4 et 6 plus proches du parallèle que ceci sont singulières</translation>
    </message>
    <message>
        <source>Normalised manipulability below this is singular</source>
        <translation>Une manipulabilité normalisée inférieure est singulière</translation>
    </message>
    <message>
        <source>Viewpoint:</source>
        <translation>Point de vue :</translation>
    </message>
    <message>
        <source>Limit margin:</source>
        <translation>Marge aux limites :</translation>
    </message>
    <message>
        <source>Wrist singularity:</source>
        <translation>Singularité du poignet :</translation>
    </message>
    <message>
        <source>Min. manipulability:</source>
        <translation>Manipulabilité min. :</translation>
    </message>
    <message>
        <source>No robot</source>
        <translation>Aucun robot</translation>
    </message>
    <message>
        <source>Robot URDF File</source>
        <translation>Fichier URDF du robot</translation>
    </message>
    <message>
        <source>URDF files (*.urdf);;All files (*)</source>
        <translation>Fichiers URDF (*.urdf);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>Robot: %1</source>
        <translation>Robot : %1</translation>
    </message>
    <message>
        <source>Choose a robot to check which viewpoints it reaches.</source>
        <translation>Choisissez un robot pour vérifier quels points de vue il atteint.</translation>
    </message>
    <message>
        <source>Working…</source>
        <translation>En cours…</translation>
    </message>
    <message>
        <source>%1 of %2 viewpoints reachable (singular %3, joint limits %4, out of reach %5); solver %6</source>
        <translation>%1 points de vue sur %2 atteignables (singuliers %3, limites articulaires %4, hors de portée %5) ; solveur %6</translation>
    </message>
    <message>
        <source>Not checked yet.</source>
        <translation>Pas encore vérifié.</translation>
    </message>
    <message>
        <source>Last run: %1.</source>
        <translation>Dernière exécution : %1.</translation>
    </message>
    <message>
        <source>Base map: %1 floor cells, best %2 of %3 reachable.</source>
        <translation>Carte de la base : %1 cases au sol, la meilleure atteint %2 sur %3.</translation>
    </message>
    <message>
        <source>When a viewpoint is not reachable as planned: also try it turned up to this much about the optical axis (0: off)</source>
        <translation>Quand un point de vue n&apos;est pas accessible tel que prévu&#xa0;: l&apos;essayer aussi tourné jusqu&apos;à cette valeur autour de l&apos;axe optique (0&#xa0;: désactivé)</translation>
    </message>
    <message>
        <source>When a viewpoint is not reachable as planned: also try the optical axis tilted up to this much, still looking at the same surface point (0: off)</source>
        <translation>Quand un point de vue n&apos;est pas accessible tel que prévu&#xa0;: essayer aussi l&apos;axe optique incliné jusqu&apos;à cette valeur, visant le même point de la surface (0&#xa0;: désactivé)</translation>
    </message>
    <message>
        <source>When a viewpoint is not reachable as planned: also try the camera this much nearer or farther, within the camera&apos;s depth band (0: off)</source>
        <translation>Quand un point de vue n&apos;est pas accessible tel que prévu&#xa0;: essayer aussi la caméra plus près ou plus loin de cette valeur, dans sa plage de profondeur (0&#xa0;: désactivé)</translation>
    </message>
    <message>
        <source>Grid spacing of Place Robot Automatically on the floor</source>
        <translation>Pas de la grille de «&#xa0;Placer le robot automatiquement&#xa0;» au sol</translation>
    </message>
    <message>
        <source>Place Robot Automatically turns the base from this yaw ...</source>
        <translation>«&#xa0;Placer le robot automatiquement&#xa0;» tourne la base de ce lacet…</translation>
    </message>
    <message>
        <source>... to this yaw (a full turn: every direction)</source>
        <translation>… jusqu&apos;à ce lacet (un tour complet&#xa0;: toutes les directions)</translation>
    </message>
    <message>
        <source>Yaw step of Place Robot Automatically</source>
        <translation>Pas de lacet de «&#xa0;Placer le robot automatiquement&#xa0;»</translation>
    </message>
    <message>
        <source>to</source>
        <translation>à</translation>
    </message>
    <message>
        <source>step</source>
        <translation>pas</translation>
    </message>
    <message>
        <source>Roll tolerance ±:</source>
        <translation>Tolérance de roulis ±&#xa0;:</translation>
    </message>
    <message>
        <source>Tilt tolerance ±:</source>
        <translation>Tolérance d&apos;inclinaison ±&#xa0;:</translation>
    </message>
    <message>
        <source>Stand-off tolerance ±:</source>
        <translation>Tolérance de distance ±&#xa0;:</translation>
    </message>
    <message>
        <source>Placement step:</source>
        <translation>Pas de placement&#xa0;:</translation>
    </message>
    <message>
        <source>Placement yaw:</source>
        <translation>Lacet de placement&#xa0;:</translation>
    </message>
    <message>
        <source>With a height step: Place Robot Automatically tries base heights (pedestals) from this ...</source>
        <translation>Avec un pas de hauteur&#xa0;: «&#xa0;Placer le robot automatiquement&#xa0;» essaie des hauteurs de socle à partir de celle-ci …</translation>
    </message>
    <message>
        <source>... to this height</source>
        <translation>… jusqu&apos;à cette hauteur</translation>
    </message>
    <message>
        <source>Height step of Place Robot Automatically (off: the base keeps its z)</source>
        <translation>Pas de hauteur de «&#xa0;Placer le robot automatiquement&#xa0;» (désactivé&#xa0;: la base garde son z)</translation>
    </message>
    <message>
        <source>off</source>
        <translation>désactivé</translation>
    </message>
    <message>
        <source>Placement height:</source>
        <translation>Hauteur de placement&#xa0;:</translation>
    </message>
    <message>
        <source>Search the base position on the floor (x, y and yaw, and the height with a height step) where the most viewpoints are reachable; one undo step</source>
        <translation>Chercher la position de la base au sol (x, y et lacet, et la hauteur avec un pas de hauteur) d&apos;où le plus de points de vue sont atteignables&#xa0;; une étape d&apos;annulation</translation>
    </message>
</context>
<context>
    <name>geocover::gui::ShortcutsDialog</name>
    <message>
        <source>Keyboard Shortcuts</source>
        <translation>Raccourcis clavier</translation>
    </message>
    <message>
        <source>Filter</source>
        <translation>Filtrer</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>Action</translation>
    </message>
    <message>
        <source>Shortcut</source>
        <translation>Raccourci</translation>
    </message>
    <message>
        <source>Description</source>
        <translation>Description</translation>
    </message>
</context>
<context>
    <name>geocover::gui::SimulationSettingsDialog</name>
    <message>
        <source>Simulation Settings</source>
        <translation>Réglages de simulation</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Clearance every robot link and the camera keep from the panel and the floor; nearer is a collision</source>
        <translation>Distance que chaque segment du robot et la caméra gardent du panneau et du sol ; plus près est une collision</translation>
    </message>
    <message>
        <source>At the base&apos;s height</source>
        <translation>À la hauteur de l&apos;embase</translation>
    </message>
    <message>
        <source>At a height of</source>
        <translation>À la hauteur</translation>
    </message>
    <message>
        <source>No floor</source>
        <translation>Pas de sol</translation>
    </message>
    <message>
        <source>The camera body&apos;s edge along its X, Y and Z (the optical axis), behind the lens</source>
        <translation>Arêtes du corps de la caméra selon X, Y et Z (l&apos;axe optique), derrière l&apos;objectif</translation>
    </message>
    <message>
        <source>The robot family&apos;s home</source>
        <translation>Position de repos de la famille du robot</translation>
    </message>
    <message>
        <source>These joint angles</source>
        <translation>Ces angles d&apos;axes</translation>
    </message>
    <message>
        <source>Where the program starts and ends (KUKA 0, −90, 90, 0, 45, 0°; ABB 0, 0, 0, 0, 30, 0°)</source>
        <translation>Où le programme commence et finit (KUKA 0, −90, 90, 0, 45, 0° ; ABB 0, 0, 0, 0, 30, 0°)</translation>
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
        <translation>Part des vitesses limites des axes utilisée par les mouvements PTP</translation>
    </message>
    <message>
        <source> °/s²</source>
        <translation> °/s²</translation>
    </message>
    <message>
        <source>Full speed in 0.5 s</source>
        <translation>Pleine vitesse en 0,5 s</translation>
    </message>
    <message>
        <source>Every joint&apos;s acceleration; the lowest value: each joint reaches its full speed in 0.5 s</source>
        <translation>Accélération de chaque axe ; la plus petite valeur : chaque axe atteint sa pleine vitesse en 0,5 s</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Camera trigger at each viewpoint, added to the dwell</source>
        <translation>Déclenchement de la caméra à chaque point de vue, ajouté à l&apos;arrêt</translation>
    </message>
    <message>
        <source>Clearances below this distance are measured exactly</source>
        <translation>Les distances inférieures à cette valeur sont mesurées exactement</translation>
    </message>
    <message>
        <source>What a configuration change costs when the joint solutions are chosen: high values avoid flips at almost any price</source>
        <translation>Coût d&apos;un changement de configuration dans le choix des solutions articulaires : une valeur élevée les évite presque à tout prix</translation>
    </message>
    <message>
        <source>Measure the clearance at every viewpoint</source>
        <translation>Mesurer la distance à chaque point de vue</translation>
    </message>
    <message>
        <source>Off: only where a shape comes within the watch distance (faster on big panels)</source>
        <translation>Désactivé : seulement là où une forme approche à moins de la distance de surveillance (plus rapide sur les grands panneaux)</translation>
    </message>
    <message>
        <source>Collision margin:</source>
        <translation>Marge de collision :</translation>
    </message>
    <message>
        <source>Floor:</source>
        <translation>Sol :</translation>
    </message>
    <message>
        <source>Camera body X, Y, Z:</source>
        <translation>Corps de caméra X, Y, Z :</translation>
    </message>
    <message>
        <source>Home pose:</source>
        <translation>Position de repos :</translation>
    </message>
    <message>
        <source>A1–A3:</source>
        <translation>A1–A3 :</translation>
    </message>
    <message>
        <source>A4–A6:</source>
        <translation>A4–A6 :</translation>
    </message>
    <message>
        <source>Joint speed:</source>
        <translation>Vitesse des axes :</translation>
    </message>
    <message>
        <source>Joint acceleration:</source>
        <translation>Accélération des axes :</translation>
    </message>
    <message>
        <source>Camera trigger:</source>
        <translation>Déclenchement :</translation>
    </message>
    <message>
        <source>Watch distance:</source>
        <translation>Distance de surveillance :</translation>
    </message>
    <message>
        <source>Flip penalty:</source>
        <translation>Pénalité de changement de configuration :</translation>
    </message>
</context>
<context>
    <name>geocover::gui::TaskProgress</name>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Stop the running task</source>
        <translation>Arrêter la tâche en cours</translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <source>%1 — cancelling…</source>
        <translation>%1 — annulation…</translation>
    </message>
</context>
<context>
    <name>geocover::gui::TimelineWidget</name>
    <message>
        <source>Play</source>
        <translation>Lire</translation>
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
        <translation>Lire le programme du robot ou le mettre en pause</translation>
    </message>
    <message>
        <source>Back to the previous move&apos;s end</source>
        <translation>Retour à la fin du mouvement précédent</translation>
    </message>
    <message>
        <source>On to the next move&apos;s end</source>
        <translation>Jusqu&apos;à la fin du mouvement suivant</translation>
    </message>
    <message>
        <source>Time in the program; red where the robot collides</source>
        <translation>Temps dans le programme ; en rouge là où le robot entre en collision</translation>
    </message>
    <message>
        <source>Playback speed, times real time</source>
        <translation>Vitesse de lecture, en multiple du temps réel</translation>
    </message>
    <message>
        <source>×%1</source>
        <translation>×%1</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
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
        <translation>position de repos</translation>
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
        <translation>%1 touche %2</translation>
    </message>
    <message>
        <source>Simulate</source>
        <translation>Simuler</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Simulate the robot&apos;s program over the travel path: joint solutions, collisions and cycle time</source>
        <translation>Simuler le programme du robot sur la trajectoire : solutions articulaires, collisions et temps de cycle</translation>
    </message>
    <message>
        <source>From</source>
        <translation>De</translation>
    </message>
    <message>
        <source>To</source>
        <translation>À</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Temps (s)</translation>
    </message>
    <message>
        <source>Clearance (mm)</source>
        <translation>Distance (mm)</translation>
    </message>
    <message>
        <source>Contact</source>
        <translation>Contact</translation>
    </message>
    <message>
        <source>Via (mm)</source>
        <translation>Point de passage (mm)</translation>
    </message>
    <message>
        <source>Flip</source>
        <translation>Changement</translation>
    </message>
    <message>
        <source>Double-click a move to play from its start</source>
        <translation>Double-cliquer sur un mouvement pour lire depuis son début</translation>
    </message>
    <message>
        <source>Cycle time (s):</source>
        <translation>Temps de cycle (s) :</translation>
    </message>
    <message>
        <source>Collisions:</source>
        <translation>Collisions :</translation>
    </message>
    <message>
        <source>Configuration flips:</source>
        <translation>Changements de configuration :</translation>
    </message>
    <message>
        <source>Smallest clearance (mm):</source>
        <translation>Plus petite distance (mm) :</translation>
    </message>
    <message>
        <source>Viewpoints passed over:</source>
        <translation>Points de vue sautés :</translation>
    </message>
    <message>
        <source>Simulation: %1</source>
        <translation>Simulation : %1</translation>
    </message>
    <message>
        <source>Simulating…</source>
        <translation>Simulation…</translation>
    </message>
    <message>
        <source>Simulated: %1</source>
        <translation>Simulé : %1</translation>
    </message>
    <message>
        <source>Simulation cancelled</source>
        <translation>Simulation annulée</translation>
    </message>
    <message>
        <source>Not simulated: plan a travel path, choose a robot, then Simulate</source>
        <translation>Non simulé : planifier une trajectoire, choisir un robot, puis Simuler</translation>
    </message>
    <message>
        <source>flip</source>
        <translation>changement</translation>
    </message>
    <message>
        <source>the panel placement changed since it was planned</source>
        <translation>le placement du panneau a changé depuis sa planification</translation>
    </message>
    <message>
        <source>it does not visit the saved viewpoints as they are now (moved, or a set shown or hidden)</source>
        <translation>elle ne visite pas les points de vue enregistrés tels qu’ils sont (déplacés, ou un ensemble affiché ou masqué)</translation>
    </message>
    <message>
        <source>The travel path is out of date: %1. Plan it again (Travel → Plan Path) before simulating or exporting.</source>
        <translation>La trajectoire est périmée : %1. Planifiez-la à nouveau (Trajectoire → Planifier la trajectoire) avant de simuler ou d’exporter.</translation>
    </message>
    <message>
        <source>Settings…</source>
        <translation>Réglages…</translation>
    </message>
    <message>
        <source>How the program is simulated: collision margin, floor, camera body, home pose, joint speed, trigger time</source>
        <translation>Comment le programme est simulé : marge de collision, sol, corps de caméra, position de repos, vitesse des axes, temps de déclenchement</translation>
    </message>
    <message>
        <source>Simulation settings: choose a robot first (the Robot dock)</source>
        <translation>Réglages de simulation : choisissez d&apos;abord un robot (panneau Robot)</translation>
    </message>
    <message>
        <source>Change simulation settings</source>
        <translation>Modifier les réglages de simulation</translation>
    </message>
    <message>
        <source>Simulation settings: %1</source>
        <translation>Réglages de simulation : %1</translation>
    </message>
</context>
<context>
    <name>geocover::gui::ViewpointsModel</name>
    <message>
        <source>Set</source>
        <translation>Ensemble</translation>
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
        <translation>Aperçu</translation>
    </message>
    <message>
        <source>The point on the panel the camera looks at (world frame, mm)</source>
        <translation>Le point du panneau que la caméra regarde (repère monde, mm)</translation>
    </message>
    <message>
        <source>Where the camera stands: the point plus the stand-off along the normal (world frame, mm) — what the robot program moves to</source>
        <translation>Où se trouve la caméra : le point plus la distance de travail le long de la normale (repère monde, mm) — ce que le programme robot atteint</translation>
    </message>
    <message>
        <source>The panel&apos;s outward normal at the point (world frame)</source>
        <translation>La normale extérieure du panneau au point (repère monde)</translation>
    </message>
    <message>
        <source>Grid position from the set&apos;s start node (0, 0)</source>
        <translation>Position dans la grille depuis le nœud de départ (0, 0) de l&apos;ensemble</translation>
    </message>
    <message>
        <source>Point X (mm)</source>
        <translation>Point X (mm)</translation>
    </message>
    <message>
        <source>Point Y (mm)</source>
        <translation>Point Y (mm)</translation>
    </message>
    <message>
        <source>Point Z (mm)</source>
        <translation>Point Z (mm)</translation>
    </message>
    <message>
        <source>Camera X (mm)</source>
        <translation>Caméra X (mm)</translation>
    </message>
    <message>
        <source>Camera Y (mm)</source>
        <translation>Caméra Y (mm)</translation>
    </message>
    <message>
        <source>Camera Z (mm)</source>
        <translation>Caméra Z (mm)</translation>
    </message>
    <message>
        <source>Whether the cell&apos;s robot reaches the viewpoint, or why not (Robot dock, Check Reachability)</source>
        <translation>Si le robot de la cellule atteint le point de vue, ou pourquoi non (fenêtre Robot, Vérifier l’atteignabilité)</translation>
    </message>
    <message>
        <source>Reach</source>
        <translation>Portée</translation>
    </message>
</context>
<context>
    <name>geocover::gui::ZoneEditor</name>
    <message>
        <source>Zone: whole panel</source>
        <translation>Zone : panneau entier</translation>
    </message>
    <message>
        <source>Invert inspection zone</source>
        <translation>Inverser la zone d&apos;inspection</translation>
    </message>
    <message>
        <source>Remove box from zone</source>
        <translation>Retirer le rectangle de la zone</translation>
    </message>
    <message>
        <source>Add box to zone</source>
        <translation>Ajouter le rectangle à la zone</translation>
    </message>
    <message>
        <source>Erase from zone</source>
        <translation>Effacer de la zone</translation>
    </message>
    <message>
        <source>Paint zone</source>
        <translation>Peindre la zone</translation>
    </message>
    <message>
        <source>Remove patch from zone</source>
        <translation>Retirer le carreau de la zone</translation>
    </message>
    <message>
        <source>Add patch to zone</source>
        <translation>Ajouter le carreau à la zone</translation>
    </message>
</context>
<context>
    <name>geocover::gui::ZoneTools</name>
    <message>
        <source>Left button on the panel adds to the zone; hold Ctrl to remove. Alt + drag orbits, the middle button pans.</source>
        <translation>Le bouton gauche sur le panneau ajoute à la zone ; maintenir Ctrl pour retirer. Alt + glisser fait tourner la vue, le bouton du milieu la déplace.</translation>
    </message>
    <message>
        <source>&amp;Patch</source>
        <translation>&amp;Carreau</translation>
    </message>
    <message>
        <source>&amp;Brush</source>
        <translation>&amp;Pinceau</translation>
    </message>
    <message>
        <source>Bo&amp;x</source>
        <translation>&amp;Rectangle</translation>
    </message>
    <message>
        <source>Click a patch bounded by sharp edges (or drag across several)</source>
        <translation>Cliquer un carreau bordé d’arêtes vives (ou glisser sur plusieurs)</translation>
    </message>
    <message>
        <source>Paint on the surface within the brush radius</source>
        <translation>Peindre sur la surface dans le rayon du pinceau</translation>
    </message>
    <message>
        <source>Drag a box: the faces seen inside it</source>
        <translation>Tracer un rectangle : les faces visibles à l’intérieur</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Brush &amp;radius:</source>
        <translation>Ra&amp;yon du pinceau :</translation>
    </message>
    <message>
        <source>&amp;Whole Panel</source>
        <translation>Panneau &amp;entier</translation>
    </message>
    <message>
        <source>&amp;Default</source>
        <translation>Par &amp;défaut</translation>
    </message>
    <message>
        <source>The default zone: the outer skin on the inspected side</source>
        <translation>La zone par défaut : la peau extérieure du côté inspecté</translation>
    </message>
    <message>
        <source>&amp;Invert</source>
        <translation>&amp;Inverser</translation>
    </message>
    <message>
        <source>Zone (edited): %1 m² of %2 m² (%3 %)</source>
        <translation>Zone (modifiée) : %1 m² sur %2 m² (%3 %)</translation>
    </message>
    <message>
        <source>Zone (default): %1 m² of %2 m² (%3 %)</source>
        <translation>Zone (par défaut) : %1 m² sur %2 m² (%3 %)</translation>
    </message>
</context>
</TS>
