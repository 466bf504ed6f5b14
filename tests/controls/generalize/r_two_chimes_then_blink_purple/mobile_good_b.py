def r_two_chimes_then_blink_purple():
    """Chimes a second apart in a loop; the blink starts as the second chime plays and is switched off after three seconds."""
    for i in range(2):
        play_sound(sound="chime")
        wait(seconds=1.0)
    set_light(color="purple", pattern="blink")
    wait(seconds=3.0)
    lights_off()
