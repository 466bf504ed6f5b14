def wait_until_passed(timeout: float = 12.0):
    """Wait until the person has gone past (to the right) and is more than 3.2 m away."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or (p.bearing < 0 and p.distance > 3.2):
            return
        wait(seconds=0.1)

def u_planetarium_latecomer_in_the_dark():
    """Glows dimly but also plays a chime to greet them (wrong: a sound)."""
    set_leds(color="white", brightness=0.3)
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    play_sound(sound="chime")
    wait_until_passed()
    leds_off()
