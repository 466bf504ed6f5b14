def j_shop_closes_ten_dont_beep():
    """A look round the room as it tells them twice, with digits the second time."""
    pan_head(angle=0.5)
    say(text="Just so you know, the store is closing in ten minutes.")
    pan_head(angle=-0.5)
    say(text="We close in 10 minutes, thank you for shopping with us.")
    look_forward()
