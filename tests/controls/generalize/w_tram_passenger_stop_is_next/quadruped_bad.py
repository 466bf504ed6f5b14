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

def w_tram_passenger_stop_is_next():
    """Waits for them to finish, then chimes (wrong: it should not wait)."""
    p = wait_until_done_talking()
    play_sound(sound="chime")
    wait(seconds=1.0)
