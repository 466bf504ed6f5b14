def i_back_75cm_red_twice_no_sound():
    """Walks back 75 cm, then flashes red twice with a beep on each flash (wrong: no sound at all)."""
    walk(distance=-0.75)
    for i in range(2):
        set_leds(color="red", duration=0.4)
        play_sound(sound="beep")
        wait(seconds=0.8)
