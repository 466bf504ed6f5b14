def v_beep_for_each_day_of_week():
    """Seven beeps, the lights switched off first to be sure."""
    leds_off()
    for i in range(7):
        play_sound(sound="beep")
        wait(seconds=0.7)
