def l_forgot_umbrella_call_after_them():
    """The alert sound and an orange flash the moment they set off."""
    for i in range(60):
        p = nearest_person()
        if p is not None and p.walking:
            break
        wait(seconds=0.1)
    play_sound(sound="alert")
    set_leds(color="orange", duration=1.5)
    wait(seconds=1.5)
