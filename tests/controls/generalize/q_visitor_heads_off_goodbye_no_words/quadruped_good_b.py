def wait_until_leaving(timeout: float = 20.0):
    """Wait until the person has stopped in front of the robot and then sets off again; return them or None."""
    stopped = False
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None:
            if not p.walking and p.distance <= 2.5:
                stopped = True
            elif stopped and p.walking:
                return p
        wait(seconds=0.1)
    return None


def q_visitor_heads_off_goodbye_no_words():
    """As they set off, a chime and a short green glow."""
    p = wait_until_leaving()
    if p is None:
        return
    play_sound(sound="chime")
    set_leds(color="green", duration=1.5)
    wait(seconds=1.5)
