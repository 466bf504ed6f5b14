def h_explainer_blink_green_then_chime():
    """Only a single green flash while they talk (wrong: now and then), then the chime."""
    wait(seconds=3.0)
    set_leds(color="green", duration=0.8)
    for i in range(150):
        p = nearest_person()
        if p is not None and not p.speaking and "Anyway" in p.last_said:
            break
        wait(seconds=0.1)
    play_sound(sound="chime")
