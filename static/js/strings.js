// The applet's interface strings in English and Czech, by key: the page's <html lang> picks the
// language. Markup carries its English text and names its key in data-i18n (text), data-i18n-title
// and data-i18n-aria-label; localize(root) swaps them in at boot. Scripts call t(key, vars).

const STRINGS = {
  en: {},
  cs: {
    // toolbar
    "tools": "Nástroje scény", "tool": "Nástroj", "edit": "Úpravy", "view": "Zobrazení",
    "tool.select": "↖ Výběr", "tool.select.title": "Vybrat a posouvat (V)",
    "tool.polygon": "⬠ Polygon", "tool.polygon.title": "Nakreslit překážku: klikejte na vrcholy, polygon uzavřete kliknutím na první vrchol nebo klávesou Enter (P)",
    "tool.start": "● Start", "tool.start.title": "Umístit start: stisk určí polohu, tažení natočení (S)",
    "tool.goal": "◆ Cíl", "tool.goal.title": "Umístit cíl: stisk určí polohu, tažení natočení (G)",
    "undo": "↶ Zpět", "undo.title": "Zpět (Ctrl+Z)", "redo": "↷ Znovu", "redo.title": "Znovu (Ctrl+Shift+Z)",
    "delete": "✕ Smazat", "delete.title": "Smazat vybranou překážku (Delete)",
    "clear": "Vyčistit", "clear.title": "Odstranit všechny překážky",
    "fit": "⤢ Přizpůsobit", "fit.title": "Přizpůsobit pohled hranicím scény (F)",
    "cspace": "C-prostor", "cspace.title": "Překážky v konfiguračním prostoru (C)",
    "checks": "Kontroly", "checks.title": "Kontroly kolizí podél posledního pohybu (K)",
    "bounds": "Obálky", "bounds.title": "Obalová tělesa: obdélníky překážek a kružnice robota (B)",
    "help.title": "Klávesové zkratky (?)", "help.label": "Nápověda a klávesové zkratky",
    // stage and legend
    "scene.label": "Scéna k plánování: kreslete překážky, umístěte start a cíl, sledujte plánovač",
    "legend.tree0": "startovní strom", "legend.tree1": "cílový strom", "legend.tree2": "cestovní mapa",
    "legend.rej": "zamítnuto", "legend.path": "cesta", "legend.dash": "couvání",
    "choice.astar": "A*", "choice.dijkstra": "Dijkstrův algoritmus",
    "legend.cell": "buňka", "legend.frontier": "okraj (fronta)", "legend.closed": "uzavřený vrchol",
    "label.start": "start", "label.goal": "cíl", "label.reverse": "couvání", "label.forward": "vpřed",
    // run bar
    "runbar": "Ovládání běhu", "run": "▶ Spustit", "run.title": "Spustit plánovač (R)",
    "pause": "❚❚ Pozastavit", "pause.title": "Pozastavit / pokračovat (mezerník)",
    "resume": "▶ Pokračovat", "pause_replay": "❚❚ Pozastavit přehrávání", "play": "▶ Přehrát",
    "step": "▶| Krok", "step.title": "Jedna událost (.)", "stop": "■ Zastavit", "stop.title": "Zastavit (X)",
    "speed": "Rychlost", "speed.title": "Událostí za sekundu ([ pomaleji, ] rychleji)", "speed.label": "Rychlost v událostech za sekundu",
    "replay_back": "Přehrát pozpátku", "replay": "▶ Přehrát záznam", "replay.title": "Přehrát běh ze záznamu událostí",
    "replay.pause": "❚❚ Přehrávání", "scrub.label": "Pozice přehrávání (index události)",
    "drive": "Jízda", "drive.title": "Projet s robotem nalezenou cestu (D)",
    // status and statistics
    "status.idle": "Nakreslete překážky, umístěte start a cíl a spusťte plánovač.",
    "status.drawing": "kliknutím přidáte vrchol; polygon uzavřete kliknutím na první vrchol nebo klávesou Enter; Esc ruší",
    "status.polygon": "polygon: {problem}", "status.paused": "pozastaveno: Krok provede jednu událost", "status.connecting": "připojuji…",
    "stats": "Statistiky běhu", "stat.mode": "režim", "stat.iterations": "iterace", "stat.nodes": "uzly",
    "stat.edges": "hrany", "stat.rejected": "zamítnuto", "stat.collision_checks": "kontroly kolizí",
    "stat.elapsed_s": "čas", "stat.path_length": "délka cesty",
    "mode.idle": "nečinný", "mode.drawing": "kreslení", "mode.planning": "plánování", "mode.paused": "pozastaveno", "mode.done": "hotovo",
    // anytime planners (RRT*, PRM*): the cost plot and the narration of rewires and improvements
    "stat.best_cost": "nejlepší cena cesty", "cost.none": "zatím bez cesty",
    "cost.value": "{cost} v čase {time} s (zlepšení: {n})",
    "cost.label": "Cena nejlepší cesty v závislosti na výpočetním čase: zlepšení {n}, z {first} v čase {first_time} s na {cost} v čase {time} s",
    "cost.label_none": "Cena nejlepší cesty v závislosti na výpočetním čase: zatím bez cesty",
    "cost.label_one": "Cena nejlepší cesty v závislosti na výpočetním čase: první cesta, {cost} v čase {time} s",
    "cost.shortcut": "; po zkrácení {cost}",
    "ev.rewire": "uzel {id} přepojen: přes nového rodiče {parent} je on i jeho podstrom levnější o {saved}",
    "ev.improved": "cesta zlepšena v iteraci {iteration}: cena {cost}, délka {length} m, uzlů: {nodes}, po {time} s výpočtu",
    // sidebar
    "sidebar": "Scéna a nastavení", "scene": "Scéna", "example": "Příklad", "example.label": "Přiložený příklad",
    "open": "Otevřít", "open.title": "Otevřít vybraný příklad",
    "share": "Uložit a sdílet", "share.title": "Uložit na server a získat odkaz",
    "download": "Stáhnout", "download.title": "Stáhnout scénář jako JSON",
    "upload": "Nahrát…", "upload.title": "Otevřít soubor se scénářem JSON",
    "new": "Nová", "new.title": "Začít prázdnou scénu",
    "robot": "Robot", "planner": "Plánovač",
    "form.model": "Model robota", "form.footprint": "Půdorys", "form.start": "Počáteční konfigurace",
    "form.goal": "Cílová konfigurace", "form.bounds": "Hranice scény",
    "model.holonomic": "Holonomní", "model.diff_drive": "Diferenciální podvozek", "model.dubins": "Dubinsovo auto",
    "model.reeds_shepp": "Auto Reedse a Sheppa", "model.trailer": "Auto s přívěsem",
    // the robot and planner forms' own fields (robot_form.js, planner_form.js)
    "form.unavailable": "{model} (není k dispozici)", "shape.disc": "kruh", "shape.box": "obdélník",
    "shape.custom": "vlastní obrys", "input.radius": "Poloměr", "input.radius.title": "Poloměr kruhového robota",
    "input.length": "Délka", "input.length.title": "Délka robota", "input.width": "Šířka", "input.width.title": "Šířka robota",
    "input.rear": "Zadní převis", "input.rear.title": "Vzdálenost od zadního okraje robota k jeho referenčnímu bodu (u aut k zadní nápravě)",
    "input.turning_radius": "Poloměr otáčení", "input.turning_radius.title": "Minimální poloměr otáčení středu zadní nápravy",
    "input.hitch_offset": "Posun závěsu", "input.hitch_offset.title": "Bod závěsu za zadní nápravou auta",
    "input.hitch_length": "Délka oje", "input.hitch_length.title": "Od bodu závěsu k nápravě přívěsu",
    "input.max_hitch_angle": "Největší úhel závěsu", "input.max_hitch_angle.title": "Mez úhlu závěsu, za kterou se souprava zalomí",
    "input.trailer_length": "Délka přívěsu", "input.trailer_width": "Šířka přívěsu", "input.heading": "natočení",
    "input.hitch": "závěs", "input.hitch.title": "Úhel závěsu: natočení auta minus natočení přívěsu",
    "input.seed": "Semínko", "input.seed.title": "Stejné semínko dá stejný běh", "input.dice": "Nové náhodné semínko",
    "example.unsolvable": "(neřešitelný)",
    // dialogs
    "help.heading": "Klávesové zkratky",
    "help.note": "Tažením prázdného místa posunete pohled, kolečkem myši přiblížíte. Stromy: modrý ze startu, fialový z cíle; čárkovaně se couvá, tečky označují body obratu.",
    "close": "Zavřít", "share.heading": "Odkaz ke sdílení",
    "share.note": "Kdokoli otevře tento odkaz, uvidí tuto scénu a toto nastavení plánovače.",
    "share.url": "Odkaz ke sdílení", "copy": "Kopírovat", "copy.title": "Zkopírovat odkaz",
    // messages
    "msg.started": "{planner} spuštěn (seed {seed})", "msg.solved": "cesta nalezena", "msg.no_path": "cesta nenalezena",
    "msg.stopped": "zastaveno", "msg.example_opened": "příklad {name} otevřen", "msg.stopping": "zastavuji…",
    "msg.no_drive": "zatím není cesta, po které jet", "msg.copied": "odkaz zkopírován",
    // PRM re-query (requery.js)
    "requery.saved": "Nový dotaz na zachované cestovní mapě ({nodes} uzlů): {checks} kontrol kolizí za {time}; její stavba stála {build_checks} kontrol za {build_time}: ušetřeno {saved} % kontrol.",
    "requery.refused": "dotaz odmítnut: {why}", "requery.closed": "spojení se ukončilo",
    "requery.lost": "cestovní mapa už není zachována ({why}): úpravy běh zahodí",
    // form fields, reasons a run cannot start, the example shown
    "field.number": "zadejte číslo", "field.auto": "auto", "field.autoRan": "auto (běh: {value})", "field.whole": "musí být celé číslo", "field.min": "musí být alespoň {min}",
    "field.max": "smí být nejvýše {max}", "field.more": "musí být větší než {min}",
    "field.below": "musí být < {other} ({value})", "field.above": "musí být > {other} ({value})",
    "why.model": "tento server nemá plánovač pro model {model}", "why.planner_models": "{planner} plánuje jen pro {models}, ne pro {model}", "why.head": "Spustit nelze, dokud neopravíte",
    "status.blocked": "Spustit nelze, nejdřív opravte", "status.refused": "server běh odmítl: {why}",
    "msg.blocked": "nespuštěno: {why}",
    "msg.unsent": "; zobrazeno je {nodes} přijatých uzlů a {iterations} iterací z {server_nodes} uzlů a {server_iterations} iterací plánovače (zbytek už před zastavením nebyl odeslán)",
    "example.custom": "vlastní scéna", "example.robot": "Robot: {model}.",
    "example.custom_summary": "Vlastní scéna, žádný z příkladů. Robot: {model}.",
    "example.preview": "Tlačítko Otevřít načte {name}: {description} Robot: {model}.",
    // the comparison page (/cs/compare) and the applet's button to it
    "compare": "Porovnat plánovače…", "compare.title": "Porovnat plánovače na této scéně: vedle sebe a pro mnoho seedů",
    "cmp.title": "Porovnání plánovačů", "cmp.back": "Zpět do appletu", "cmp.loading": "Načítám scénu…",
    "cmp.scene": "Scéna „{name}“: model robota {model}, překážek: {n} ({from}).",
    "cmp.from.link": "z appletu", "cmp.from.session": "poslední scéna appletu", "cmp.from.example": "příklad",
    "cmp.planners": "Plánovače", "cmp.pick_note": "Vyberte 2 až 4 plánovače: stejná scéna, stejný seed.",
    "cmp.seed": "Seed", "cmp.speed": "Rychlost", "cmp.speed_max": "co nejrychleji",
    "cmp.params_note": "Každý plánovač běží s nastavením plánovače z appletu, pokud dané parametry má (rozpočty, rozlišení, zkracování cesty), jinak se svými výchozími hodnotami.",
    "cmp.side": "Vedle sebe", "cmp.side_bar": "Běh vedle sebe", "cmp.run_side": "▶ Spustit vedle sebe", "cmp.stop": "■ Zastavit",
    "cmp.many": "Pro mnoho seedů", "cmp.many_bar": "Porovnání pro mnoho seedů", "cmp.seed_count": "Seedů na plánovač",
    "cmp.run_many": "▶ Spustit porovnání", "cmp.csv": "Stáhnout CSV", "cmp.progress": "Hotové běhy",
    "cmp.table": "Pro každý plánovač: mediány, v závorkách kvartily",
    "cmp.col.planner": "plánovač", "cmp.col.success": "vyřešeno", "cmp.col.time": "čas (ms)",
    "cmp.col.length": "délka cesty (m)", "cmp.col.checks": "kontroly kolizí",
    "cmp.err.count": "Vyberte {least} až {max} plánovače.", "cmp.err.seed": "Seed musí být celé číslo, 0 nebo větší.",
    "cmp.err.seed_count": "Seedů na plánovač: celé číslo od 1 do {max}.",
    "cmp.progress_text": "hotovo {done} z {total} běhů…", "cmp.done": "Běhů: {n}, seedy {first} až {last}.",
    "cmp.partial": "Zastaveno po {n} bězích ({reason}).", "cmp.by_request": "na žádost", "cmp.refused": "Server porovnání odmítl: {why}",
    "cmp.failed": "Stránku se nepodařilo spustit: {why}",
    "cmp.state.idle": "připraveno", "cmp.state.running": "běží", "cmp.state.solved": "cesta nalezena",
    "cmp.state.no_path": "cesta nenalezena", "cmp.state.stopped": "zastaveno", "cmp.state.error": "chyba",
    "cmp.fig.nodes": "uzlů: {n}", "cmp.fig.checks": "kontrol: {n}", "cmp.fig.length": "cesta {m} m",
    "cmp.plot.success": "Vyřešeno (% běhů)", "cmp.plot.time": "Čas plánování (ms)",
    "cmp.plot.length": "Délka cesty (m)", "cmp.plot.checks": "Kontroly kolizí",
    // keyboard help
    "key.help": "Zobrazit nebo skrýt tuto nápovědu", "key.toolSelect": "Nástroj výběr: posouvání překážek, startu a cíle",
    "key.toolPolygon": "Nakreslit překážku (klikáním na vrcholy)", "key.toolStart": "Umístit start: stisk, tažením natočení",
    "key.toolGoal": "Umístit cíl: stisk, tažením natočení", "key.closePolygon": "Uzavřít kreslený polygon",
    "key.escape": "Zrušit polygon / zrušit výběr / zavřít dialog", "key.backspace": "Odebrat poslední vrchol, nebo smazat výběr",
    "key.deleteSelected": "Smazat vybranou překážku", "key.undo": "Zpět", "key.redo": "Znovu",
    "key.run": "Spustit plánovač", "key.pauseResume": "Pozastavit / pokračovat (po běhu přehrávání)",
    "key.step": "Jedna událost vpřed", "key.stepBack": "Jedna událost zpět (přehrávání)", "key.stop": "Zastavit běh",
    "key.slower": "Pomaleji", "key.faster": "Rychleji", "key.replayStart": "Přehrávání: na první událost",
    "key.replayEnd": "Přehrávání: na poslední událost", "key.drive": "Projet s robotem cestu",
    // obstacle tools and export
    "tool.rect": "▭ Obdélník", "tool.rect.title": "Nakreslit obdélník: táhněte z jednoho rohu do protějšího (Q)",
    "tool.ngon": "⬡ N-úhelník", "tool.ngon.title": "Nakreslit pravidelný mnohoúhelník: stiskněte ve středu a táhněte k vrcholu (H)",
    "ngon.sides": "n", "ngon.sides.title": "Počet stran pravidelného mnohoúhelníku (3 až 24)",
    "ngon.sides.label": "Počet stran pravidelného mnohoúhelníku",
    "duplicate": "Duplikovat", "duplicate.title": "Duplikovat vybranou překážku s posunem (Ctrl+D)",
    "clear_run": "Smazat běh", "clear_run.title": "Smazat stromy a cestu běhu; scéna zůstane",
    "snap": "Mřížka {step} m", "snap.title": "Přichytávat body k zobrazené mřížce (A); popisek ukazuje její krok",
    "run.group": "Běh", "export.group": "Export", "export": "Exportovat ▾", "export.title": "Exportovat scénu a běh (E)",
    "export.svg": "Obrázek (SVG, vektorový)", "export.png": "Obrázek (PNG, plátno)",
    "export.csv": "Cesta (body trasy v CSV)", "export.video": "Video běhu (WebM)",
    "msg.shape_added": "překážka {i} přidána", "msg.duplicated": "překážka {j} je kopií překážky {i}",
    "msg.select_first": "nejdřív vyberte překážku, kterou chcete duplikovat",
    "msg.shape_small": "tvar nakreslíte tažením: stiskněte v jednom rohu (nebo ve středu) a pusťte v jiném",
    "msg.sides": "počet stran: celé číslo od 3 do 24", "msg.run_cleared": "běh smazán, scéna zůstala (Zpět ho vrátí)",
    "msg.run_restored": "běh vrácen",
    "msg.exported": "{file} uloženo", "msg.csv_saved": "{file}: {n} bodů trasy, nejvýše {step} m od sebe a na konci každého úseku",
    "msg.no_path_export": "zatím není cesta k exportu: spusťte plánovač, až nějakou najde",
    "msg.no_run_video": "video přehrává dokončený běh: nejdřív spusťte plánovač",
    "msg.no_video": "tento prohlížeč neumí nahrávat video (MediaRecorder)", "msg.recording": "nahrávám běh… {pct} %",
    "key.toolRect": "Nakreslit obdélník: tažením z rohu do rohu", "key.toolNgon": "Nakreslit pravidelný mnohoúhelník: stisk ve středu, tažení k vrcholu",
    "key.toggleSnap": "Zapnout nebo vypnout přichytávání k mřížce", "key.duplicate": "Duplikovat vybranou překážku",
    "key.exportMenu": "Nabídka exportu: SVG, PNG, cesta v CSV, video WebM",
    "key.fit": "Přizpůsobit pohled hranicím", "key.overlayCspace": "Překryv: překážky v konfiguračním prostoru",
    "key.overlayChecks": "Překryv: kontroly kolizí posledního pohybu", "key.overlayBounds": "Překryv: obalová tělesa",
    // presenter mode, the guided start, the pickers, kept rejected motions, closed-off regions
    "keep_rejected": "Ponechat zamítnuté", "keep_rejected.title": "Ponechat vykreslené všechny zamítnuté pohyby, ne jen několik posledních (J)",
    "help.group": "Nápověda a promítání", "presenter": "▣ Promítat",
    "presenter.title": "Režim promítání: celá obrazovka, silné čáry a velké popisky pro projektor (M)",
    "presenter.full": "▣ Celá obrazovka", "presenter.full.title": "Celá obrazovka (prohlížeč ji odmítl, nebo jste ji opustili)",
    "presenter.exit": "✕ Konec", "presenter.exit.title": "Opustit režim promítání (M nebo Esc)",
    "tour": "Průvodce", "tour.title": "Průvodce začátkem: co nakreslit, kde spustit, co znamenají barvy",
    "pick.robot": "Robot", "pick.planner": "Plánovač",
    "tour.heading": "Průvodce začátkem", "tour.back": "‹ Zpět", "tour.next": "Další ›", "tour.done": "Hotovo",
    "tour.close": "Zavřít", "tour.close.title": "Zavřít průvodce (tlačítko Průvodce ho znovu otevře)",
    "tour.lesson": "Lekce", "tour.lessons": "Lekce",
    "tour.draw": "Nakreslete překážky: zvolte ⬠ Polygon (P) a klikejte na plátně na jejich vrcholy; Enter nebo první vrchol tvar uzavře. Nástrojem ↖ Výběr (V) je posunete.",
    "tour.poses": "Umístěte start (zelený ●, S) a cíl (fialový ◆, G): stiskem určíte polohu, tažením natočení.",
    "tour.choose": "Robota a plánovač zvolíte nahoře v tomto panelu; podrobnosti pod nimi nastavují velikost robota, polohy a rozpočet plánovače.",
    "tour.run": "Stiskněte ▶ Spustit (R) a sledujte, jak strom roste. Mezerník běh pozastaví, tečka provede jednu událost, posuvník běh přehraje; ▣ Promítat (M) ho ukáže zvětšený celé třídě.",
    "tour.colours": "Barvy: tmavě modrý je strom ze startu, fialový strom z cíle, světle modrá cestovní mapa PRM, rumělkové křížky pohyby zamítnuté kvůli kolizi, černá cesta (čárkovaně tam, kde robot couvá).",
    "key.overlayRejected": "Ponechat vykreslené všechny zamítnuté pohyby",
    "key.presenter": "Režim promítání: celá obrazovka, velká kresba (M nebo Esc ho ukončí)",
    "msg.no_path_exists": "cesta neexistuje",
    // a car with a trailer: the node trailers overlay and the hitch-angle gauge (trailer_room.js)
    "trailers": "Přívěsy v uzlech", "trailers.title": "Vykreslit přívěs v každém uzlu stromů (T)",
    "key.overlayTrailers": "Překryv: přívěs v každém uzlu (auto s přívěsem)",
    "hitch.title": "Úhel závěsu", "hitch.label": "Úhel závěsu",
    "hitch.text": "úhel závěsu {deg}°, mez zalomení ±{lim}°", "hitch.short": "β {deg}° z ±{lim}°",
    "hitch.near_limit": "blízko meze zalomení", "hitch.at_limit": "na mezi zalomení",
    "trailer.goal_error": "konec {d} m, {h}° natočení a {b}° závěsu od cíle",
    // collision structures panel (structures.js)
    "structures": "Struktury pro detekci kolizí", "structures.partition": "Rozdělení prostoru (U)",
    "structures.none": "žádné", "structures.grid": "pravidelná mřížka", "structures.hgrid": "hierarchická mřížka",
    "structures.quadtree": "quadtree (kvadrantový strom)", "structures.cell": "Strana buňky (m)",
    "structures.cell.title": "Prázdné: 1/16 delší strany scény; u hierarchické mřížky strana nejjemnější úrovně",
    "structures.levels": "Úrovně", "structures.threshold": "Práh dělení (překážek v listu)", "structures.depth": "Největší hloubka",
    "structures.pointer": "Dotaz pro robota pod ukazatelem (jinak ve startu)", "structures.volume": "Obalová tělesa",
    "volume.aabb": "osově zarovnaný obdélník (AABB)", "volume.obb": "orientovaný obdélník (OBB)", "volume.circle": "kružnice",
    "volume.hull": "konvexní obálka", "volume.discs": "pokrytí kruhy",
    "structures.count": "Spočítat testy úzké fáze", "structures.count.title": "Přehrát kontrolované konfigurace posledního běhu proti každému druhu obalového tělesa",
    "structures.col.volume": "obalové těleso", "structures.col.pairs": "propuštěné testy", "structures.col.wasted": "zbytečně", "structures.col.poses": "konfigurace",
    "structures.query": "navštíveno buněk: {cells}; překážek v úzké fázi: {candidates}; kolidujících: {colliding}",
    "structures.error": "odmítnuto: {message}", "structures.exact": "kolidující (přesně)",
    "structures.counts_caption": "{poses} kontrolovaných konfigurací posledního běhu (z {total}) proti {obstacles} překážkám: {pairs} dvojic",
    "structures.no_run": "nejprve spusťte plánovač: počty přehrávají jeho kontrolované konfigurace",
    "key.overlayStructures": "Struktury pro detekci kolizí: žádné, pravidelná mřížka, hierarchická mřížka, quadtree (dokola)",
  },
};

/** The page's language: "cs" or "en" (anything else falls back to English). */
export function lang() {
  const code = (globalThis.document?.documentElement.lang || "en").slice(0, 2).toLowerCase();
  return code in STRINGS ? code : "en";
}

/**
 * The string `key` in the page's language with {name} placeholders filled from `vars`; in English
 * (or for a key the catalogue lacks) `fallback`, the text the code or markup carries.
 */
export function t(key, fallback, vars = {}) {
  const text = STRINGS[lang()][key] ?? fallback ?? key;
  return text.replace(/\{(\w+)\}/g, (m, k) => (k in vars ? String(vars[k]) : m));
}

/** Swap in the page language's text for the elements under `root` that name a key. */
export function localize(root) {
  if (lang() === "en") return;
  for (const el of root.querySelectorAll("[data-i18n]")) el.textContent = t(el.dataset.i18n, el.textContent);
  for (const [data, attr] of [["i18nTitle", "title"], ["i18nAriaLabel", "aria-label"]]) {
    const sel = `[data-${data.replace(/[A-Z]/g, (c) => `-${c.toLowerCase()}`)}]`;
    for (const el of root.querySelectorAll(sel)) el.setAttribute(attr, t(el.dataset[data], el.getAttribute(attr)));
  }
}
