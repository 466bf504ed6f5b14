def s_hotel_housekeeper_trolley_keep_still():
    """Beeps and walks on at once (wrong: moves while they move aside)."""
    play_sound(sound="beep")
    walk(distance=4.5, speed=0.5)
