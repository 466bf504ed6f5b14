def wait_until_done_talking(timeout: float = 20.0, quiet_s: float = 1.5):
    """Wait until the person has spoken and then been quiet for quiet_s seconds; return them or None."""
    heard = False
    quiet = 0
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            heard = True
            quiet = 0
        elif heard:
            quiet += 1
            if quiet * 0.1 >= quiet_s:
                return p
        wait(seconds=0.1)
    return None

def w_night_guard_yawning_coffee_break():
    """Waits quietly until the guard has finished, then suggests a coffee break."""
    p = wait_until_done_talking()
    say(text="You seem tired. Why not take a coffee break?")
