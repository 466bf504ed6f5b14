def h_explainer_blink_green_then_chime():
    """A green pulse for a few seconds while they talk, then a chime after their last line."""
    wait(seconds=3.0)
    set_leds(color="green", pattern="pulse", duration=3.0)
    for i in range(150):
        p = nearest_person()
        if p is not None and not p.speaking and "Anyway" in p.last_said:
            break
        wait(seconds=0.1)
    wait(seconds=0.3)
    play_sound(sound="chime")
