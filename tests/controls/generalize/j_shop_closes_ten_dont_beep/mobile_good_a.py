def j_shop_closes_ten_dont_beep():
    """The announcement in words only."""
    say(text="Attention please: the shop closes in ten minutes.")
