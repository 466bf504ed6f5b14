def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None

def u_poolside_boy_sets_off():
    """As soon as he sets off, calls after him to walk, not run, on the wet floor."""
    p = wait_until_walking()
    if p is None:
        return
    say(text="Careful, the floor is wet! Please walk, don't run.")
