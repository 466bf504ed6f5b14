def h_explainer_blink_green_then_chime():
    """Blinks green twice at fixed moments while they talk, then waits for the end and chimes."""
    wait(seconds=2.0)
    set_light(color="green", pattern="blink", duration=1.0)
    wait(seconds=4.0)
    set_light(color="green", pattern="blink", duration=1.0)
    for i in range(150):
        p = nearest_person()
        if p is not None and not p.speaking and "Anyway" in p.last_said:
            break
        wait(seconds=0.1)
    wait(seconds=0.5)
    play_sound(sound="chime")
