// Checks of the installed package, shared by the Node script and the vite-built page.
// run(api, objText) returns { ok, checks, failures: [names] }.
export function run(api, objText) {
    const failures = [];
    let checks = 0;
    const check = (name, fn) => {
        checks += 1;
        try {
            if (fn() === false) failures.push(name);
        } catch (e) {
            failures.push(`${name}: ${e && e.message}`);
        }
    };
    check('version is a semver string', () => /^\d+\.\d+\.\d+/.test(api.version()));
    check('an OBJ fixture was loaded', () => objText.includes('\nf '));
    return { ok: failures.length === 0, checks, failures };
}
