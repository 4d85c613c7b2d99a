// SPDX-License-Identifier: MIT
//
// The README's GitHub Actions workflow, as a CI engineer pastes it: it must parse as YAML,
// pass GitHub's workflow schema, and its steps must work when run as written. node
// workflow.mjs README ILLUM SCENES_DIR WORK_DIR; exits 1 naming what broke.
import { validateWorkflow } from '@action-validator/core';
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import YAML from 'yaml';

const [readmePath, illum, scenesDir, work] = process.argv.slice(2);
const readme = fs.readFileSync(readmePath, 'utf8');
const fail = (message) => {
  console.error(`workflow.mjs: ${message}`);
  process.exit(1);
};

// The ```yaml block that opens with the workflow's file name, and the ```sh block of goldens.
const block = (language, firstLine) => {
  const fence = '```' + language + '\n' + firstLine;
  const start = readme.indexOf(fence);
  if (start < 0) fail(`the README has no \`\`\`${language} block starting '${firstLine}'`);
  const body = start + ('```' + language + '\n').length;
  return readme.slice(body, readme.indexOf('\n```', body) + 1);
};
const source = block('yaml', '# .github/workflows/frames.yml');
const goldens = block('sh', '# From the folder that holds illum/ and project/');

const document = YAML.parseDocument(source, { strict: true, uniqueKeys: true, prettyErrors: true });
if (document.errors.length) fail(`not valid YAML: ${document.errors.map(String).join('; ')}`);
const workflow = document.toJS();
const state = validateWorkflow(source);
if (state.errors.length)
  fail(`not a valid workflow: ${state.errors.map((e) => `${e.path ?? ''} ${e.title}: ${e.detail ?? ''}`).join('; ')}`);
console.log('parses as YAML and passes the GitHub workflow schema');

const job = Object.values(workflow.jobs)[0];
if (workflow.permissions?.checks !== 'write') fail('permissions.checks is not write (the JUnit action needs it)');
const steps = job.steps;
const named = (prefix) => steps.find((step) => (step.name ?? '').startsWith(prefix)) ?? fail(`no step named '${prefix}...'`);
if (named('Build illum').run.trim().split(/\s+/)[0] !== 'illum/scripts/setup')
  fail("'Build illum' does not run illum/scripts/setup, the script this project's CI runs");
const upload = named('Keep the frames').with.path;
for (const wanted of ['project/out/**/*.png', 'project/out/junit.xml'])
  if (!upload.includes(wanted)) fail(`the upload step does not keep ${wanted}`);

// A checkout laid out as the workflow's: illum/ (only its binary is needed) beside project/.
fs.rmSync(work, { recursive: true, force: true });
const binary = path.join(work, 'illum/build/release/app/illum');
fs.mkdirSync(path.dirname(binary), { recursive: true });
fs.symlinkSync(path.resolve(illum), binary);
const project = path.join(work, 'project');
fs.mkdirSync(path.join(project, 'scenes'), { recursive: true });
for (const name of fs.readdirSync(scenesDir).filter((n) => n.endsWith('.gltf')))
  fs.copyFileSync(path.join(scenesDir, name), path.join(project, 'scenes', name));

// The README's goldens command, run from the folder that holds illum/ and project/, then each
// shard's render step as the runner would run it.
const make = goldens.split('\n').find((line) => line.includes('illum/build/release/app/illum render'));
if (!make) fail('the goldens block has no illum render command');
const shell = (command, cwd) => spawnSync('bash', ['-e', '-c', command], { cwd, encoding: 'utf8' });
// As written, but with the throw-away frames kept inside the work folder.
const made = shell(make.replace('/tmp/frames', `${work}/golden-frames`), work);
if (made.status !== 0) fail(`the goldens command exited ${made.status}:\n${made.stderr}`);
const render = named('Render and check');
const runShards = () =>
  job.strategy.matrix.shard.map((shard) => {
    const command = render.run.replaceAll('${{ matrix.shard }}', String(shard));
    const result = shell(command, path.join(work, render['working-directory']));
    const junit = path.join(project, 'out/junit.xml');
    if (!fs.existsSync(junit)) fail(`shard ${shard} wrote no out/junit.xml:\n${result.stderr}`);
    fs.renameSync(junit, path.join(work, `junit-${shard}.xml`));
    return result;
  });
const passing = runShards();
passing.forEach((result, i) => {
  if (result.status !== 0) fail(`shard ${i + 1} exited ${result.status} on fresh goldens:\n${result.stderr}`);
});
const cases = passing.map((_, i) => (fs.readFileSync(path.join(work, `junit-${i + 1}.xml`), 'utf8').match(/<testcase /g) ?? []).length);
const scenes = fs.readdirSync(path.join(project, 'scenes')).length;
if (cases.reduce((a, b) => a + b, 0) !== scenes * 5)
  fail(`the shards' JUnit files hold ${cases} testcases, not one per frame of ${scenes} scenes x 5 programs`);
console.log(`the goldens command and ${passing.length} shards pass: ${cases.join(' + ')} testcases`);

// A changed material fails its shard alone, with exit 1 and a failure in its JUnit file.
const torus = path.join(project, 'scenes/torus.gltf');
fs.writeFileSync(torus, fs.readFileSync(torus, 'utf8').replace('"shininess": 40', '"shininess": 20'));
const failing = runShards().map((result) => result.status);
if (failing.filter((status) => status === 1).length !== 1 || failing.some((s) => s !== 0 && s !== 1))
  fail(`with the torus changed the shards exited ${failing}, not one 1 and the rest 0`);
console.log(`with the torus changed, the shards exit ${failing.join(', ')}`);
