def u_community_centre_blind_man_calls():
    """Blinks its LEDs as it walks over, without a sound (wrong: he cannot see it)."""
    p = nearest_person()
    if p is None:
        return
    set_leds(color="white", pattern="blink")
    navigate_to_person(person=p, distance=1.0)
    leds_off()
