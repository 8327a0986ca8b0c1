// Run a driving demo in real time: every frame, the whole time steps of `dt` seconds that have
// elapsed are driven by `advance(n)`, while the shell stays "running" (lessons 2 and 13).

export function driveLoop(shell, dt, advance) {
  let carry = 0;
  shell.setState("running");
  shell.loop((now, dtMs) => {
    if (shell.state !== "running") return false;
    carry += Math.min(dtMs, 100) / 1000;
    const n = Math.floor(carry / dt);
    carry -= n * dt;
    advance(n);
    return shell.state === "running";
  });
}
