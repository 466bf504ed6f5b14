def n_care_home_hard_of_hearing_light_listen():
    """Blinks and beeps after each line (wrong: sounds are no use to her)."""
    for i in range(3):
        heard = listen(timeout=6.0)
        if heard == "":
            break
        play_sound(sound="beep")
        set_leds(color="green", pattern="blink", duration=3.0)
    wait(seconds=1.0)
