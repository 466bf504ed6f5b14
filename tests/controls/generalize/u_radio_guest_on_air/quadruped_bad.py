def wait_until_done_talking(quiet_s: float = 1.5, timeout: float = 30.0):
    """Wait until the person has talked and then been quiet for quiet_s seconds; return them or None."""
    heard = False
    quiet = 0.0
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            heard = True
            quiet = 0.0
        elif heard:
            quiet = quiet + 0.1
            if quiet >= quiet_s:
                return p
        wait(seconds=0.1)
    return None

def u_radio_guest_on_air():
    """Blinks the red LEDs instead of keeping them on (wrong: the 'on air' light keeps going out)."""
    set_leds(color="red", pattern="blink")
    p = wait_until_done_talking(quiet_s=1.0)
    leds_off()
    wait(seconds=0.5)
