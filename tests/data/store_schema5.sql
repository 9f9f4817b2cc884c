PRAGMA user_version = 5;
-- Written by suffosion 0a9bd63: one traction test of data/scenes/traction_test.toml (sqlite3 .dump).
PRAGMA foreign_keys=OFF;
BEGIN TRANSACTION;
CREATE TABLE runs (
        id INTEGER PRIMARY KEY AUTOINCREMENT,
        name TEXT NOT NULL, kind TEXT NOT NULL,
        scene TEXT NOT NULL, scene_hash TEXT NOT NULL, code_version TEXT NOT NULL, seed INTEGER,
        started TEXT NOT NULL, ended TEXT,
        status TEXT NOT NULL CHECK (status IN ('running', 'finished', 'failed', 'interrupted')),
        reason TEXT, wall_s REAL, out_dir TEXT);
INSERT INTO runs VALUES(1,'traction_test','traction',replace('[dem]\ndamage_exponent = 2.0\ndamage_rate = 0.0\ndamage_threshold = 0.5\nmoment_arm = 0.0\n\n[sample]\nbond_strength = 10.0\nfriction = 0.5\ngrain_density = 2500.0\nheight = 0.02\nlength = 0.040000000000000001\nmean_radius = 0.0015\nnormal_stiffness = 4000000.0\nradius_spread = 0.20000000000000001\nseed = 1\n\n[scene]\nkind = ''traction''\nname = ''traction_test''\n\n[traction]\ngrip_width = 0.0030000000000000001\nwave_passes = 40.0\n','\n',char(10)),'f0ad1b6e5106480e','0.1.0+0a9bd63',1,'2026-12-24T19:39:50Z','2026-12-24T19:39:51Z','finished','',0.0067317729999999999235,'/tmp/v5/traction');
CREATE TABLE results (
        run_id INTEGER NOT NULL REFERENCES runs(id), key TEXT NOT NULL, value REAL,
        PRIMARY KEY (run_id, key));
INSERT INTO results VALUES(1,'bonds',161.0);
INSERT INTO results VALUES(1,'grains',90.0);
INSERT INTO results VALUES(1,'kappa',0.53871975289063778191);
INSERT INTO results VALUES(1,'peak_displacement_m',2.3520000000000001816e-05);
INSERT INTO results VALUES(1,'peak_stress_pa',1795.7325096354591096);
CREATE TABLE timeseries (
        run_id INTEGER NOT NULL REFERENCES runs(id), time_s REAL NOT NULL, quantity TEXT NOT NULL, value REAL);
CREATE TABLE analyses (
        run_id INTEGER PRIMARY KEY REFERENCES runs(id), regime TEXT NOT NULL, confidence REAL,
        evidence TEXT, analysed TEXT NOT NULL, decided_by TEXT);
CREATE TABLE run_params (
        run_id INTEGER NOT NULL REFERENCES runs(id), key TEXT NOT NULL, value REAL NOT NULL, unit TEXT,
        PRIMARY KEY (run_id, key));
INSERT INTO run_params VALUES(1,'dem.damage_exponent',2.0,'1');
INSERT INTO run_params VALUES(1,'dem.damage_rate',0.0,'1/s');
INSERT INTO run_params VALUES(1,'dem.damage_threshold',0.5,'1');
INSERT INTO run_params VALUES(1,'dem.moment_arm',0.0,'m');
INSERT INTO run_params VALUES(1,'sample.bond_strength',10.0,'N/m');
INSERT INTO run_params VALUES(1,'sample.friction',0.5,'1');
INSERT INTO run_params VALUES(1,'sample.grain_density',2500.0,'kg/m³');
INSERT INTO run_params VALUES(1,'sample.height',0.020000000000000000416,'m');
INSERT INTO run_params VALUES(1,'sample.length',0.040000000000000000832,'m');
INSERT INTO run_params VALUES(1,'sample.mean_radius',0.0015000000000000000312,'m');
INSERT INTO run_params VALUES(1,'sample.normal_stiffness',4000000.0,'N/m');
INSERT INTO run_params VALUES(1,'sample.radius_spread',0.2000000000000000111,'1');
INSERT INTO run_params VALUES(1,'sample.seed',1.0,'1');
INSERT INTO run_params VALUES(1,'traction.grip_width',0.0030000000000000000624,'m');
INSERT INTO run_params VALUES(1,'traction.wave_passes',40.0,'1');
CREATE TABLE sweeps (
        id INTEGER PRIMARY KEY, kind TEXT NOT NULL CHECK (kind IN ('ensemble', 'map', 'atlas')), name TEXT NOT NULL,
        vary TEXT NOT NULL, out_dir TEXT NOT NULL, created TEXT NOT NULL, UNIQUE (kind, out_dir));
CREATE TABLE sweep_runs (
        sweep_id INTEGER NOT NULL REFERENCES sweeps(id), run_id INTEGER NOT NULL REFERENCES runs(id),
        point TEXT NOT NULL, PRIMARY KEY (sweep_id, run_id));
CREATE TABLE run_files (
        run_id INTEGER NOT NULL REFERENCES runs(id), name TEXT NOT NULL, size INTEGER NOT NULL,
        hash TEXT NOT NULL, content BLOB NOT NULL, PRIMARY KEY (run_id, name));
DELETE FROM sqlite_sequence;
INSERT INTO sqlite_sequence VALUES('runs',1);
CREATE INDEX timeseries_run ON timeseries (run_id, quantity, time_s);
COMMIT;
