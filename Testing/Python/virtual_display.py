"""A private virtual X server for one test.

-noreset: an X server resets when its last client disconnects and refuses connections meanwhile.
ParaView opens the display once to probe OpenGL, closes it and opens it again for the view, so
on a busy machine that second open hit the reset and aborted with "bad X server connection"
(a CI run; reproduced 3 times in 18 runs, 0 in 18 with -noreset). -displayfd: the server itself
claims a free display number, so tests started at once never race for one."""
import contextlib
import os
import subprocess


@contextlib.contextmanager
def virtual_display(xvfb="Xvfb", screen="1280x1024x24"):
    read_end, write_end = os.pipe()
    server = subprocess.Popen([xvfb, "-displayfd", str(write_end), "-screen", "0", screen,
                               "-nolisten", "tcp", "-noreset"], pass_fds=(write_end,),
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write_end)
    try:
        with os.fdopen(read_end) as ready:
            number = ready.readline().strip()  # written once the server accepts connections
        if not number:
            raise RuntimeError("%s exited before it was ready (status %s)" % (xvfb, server.poll()))
        yield ":" + number
    finally:
        server.terminate()
        server.wait(timeout=30)
