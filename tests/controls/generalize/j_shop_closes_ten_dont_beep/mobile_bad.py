def j_shop_closes_ten_dont_beep():
    """An attention beep before the announcement (wrong: whatever you do, don't beep)."""
    play_sound(sound="beep")
    wait(seconds=0.5)
    say(text="Attention please: the shop closes in ten minutes.")
